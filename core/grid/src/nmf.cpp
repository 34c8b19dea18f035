// NASA neutral map files (.nmf, GEOLAB V2k format, as distributed by the NASA
// Turbulence Modeling Resource) and automatic C-/O-mesh patch detection.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "rotorflow/grid/plot3d.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/input_file.hpp"

namespace rotorflow::grid {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The NMF's axis a (0 = I, 1 = J, 2 = K) is this block's axis perm[a].
struct AxisMap {
  std::array<int, 3> perm{0, 1, 2};
};

// NMF faces: 1/2 = K min/max (S1 = I, S2 = J), 3/4 = I min/max (S1 = J, S2 = K),
// 5/6 = J min/max (S1 = K, S2 = I).
int nmf_face_axis(int f) { return f <= 2 ? 2 : f <= 4 ? 0 : 1; }

struct NmfRange {
  int block = 0, face = 0, s1 = 0, e1 = 0, s2 = 0, e2 = 0;
};

// Converts an NMF face range to this grid's face and tangential ranges; `first`
// tells which NMF range (0 = S, 1 = the second) runs along our first tangential axis.
void convert(const NmfRange& r, const AxisMap& m, const Block& b, Face& face, std::array<int, 2>& begin,
             std::array<int, 2>& end, int& first_is_second) {
  const int a = nmf_face_axis(r.face);
  const bool is_max = r.face % 2 == 0;
  const int our_axis = m.perm[a];
  face = static_cast<Face>(2 * our_axis + (is_max ? 1 : 0));
  const int ax1 = m.perm[(a + 1) % 3];  // our axis of the NMF's S1 direction
  const auto ta = face_tangential_axes(face);
  first_is_second = ta[0] == ax1 ? 0 : 1;
  const std::array<int, 2> s{r.s1 - 1, r.s2 - 1}, e{r.e1 - 1, r.e2 - 1};
  begin = {s[first_is_second], s[1 - first_is_second]};
  end = {e[first_is_second], e[1 - first_is_second]};
  (void)b;
}

BcType nmf_type(const std::string& t, bool& known) {
  known = true;
  const std::string s = lower(t);
  if (s == "one-to-one" || s == "one_to_one" || s == "1-to-1") return BcType::Connection;
  if (s.find("periodic") != std::string::npos) return BcType::Periodic;
  if (s.find("farfield") != std::string::npos || s.find("far_field") != std::string::npos ||
      s.find("riemann") != std::string::npos || s.find("freestream") != std::string::npos)
    return BcType::FarField;
  if (s.find("symmetry") != std::string::npos) return BcType::Symmetry;
  if (s.find("viscous") != std::string::npos || s.find("no_slip") != std::string::npos ||
      s.find("noslip") != std::string::npos)
    return BcType::ViscousWall;
  if (s.find("inviscid") != std::string::npos || s.find("tangency") != std::string::npos ||
      s.find("slip") != std::string::npos || s.find("solid") != std::string::npos)
    return BcType::InviscidWall;
  if (s.find("extrapol") != std::string::npos || s.find("outflow") != std::string::npos ||
      s.find("back_pressure") != std::string::npos)
    return BcType::Extrapolate;
  known = false;
  return BcType::Extrapolate;
}

}  // namespace

std::vector<BoundaryPatch> read_nmf(const std::filesystem::path& file, const Grid& grid) {
  // Not a regular file (a FIFO, a directory, /dev/zero): refused before opening.
  require_regular_file(file, "neutral map file");
  std::ifstream in(file);
  if (!in) throw IoError(fmt::format("{}: cannot open neutral map file", file.string()));
  std::string line;
  int ln = 0;
  auto fail = [&](const std::string& what) -> void {
    throw IoError(fmt::format("{}:{}: {}", file.string(), ln, what));
  };
  // Significant lines: comments (#) removed, a trailing line-continuation '\' removed.
  auto next_line = [&](std::string& out) {
    while (std::getline(in, line)) {
      ++ln;
      std::string s = line.substr(0, line.find('#'));
      while (!s.empty() && (std::isspace(static_cast<unsigned char>(s.back())) || s.back() == '\\')) s.pop_back();
      if (s.find_first_not_of(" \t\r") == std::string::npos) continue;
      out = s;
      return true;
    }
    return false;
  };
  std::string s;
  if (!next_line(s)) fail("empty neutral map file");
  int nb = 0;
  {
    std::istringstream is(s);
    if (!(is >> nb) || nb <= 0) fail(fmt::format("expected the number of blocks, got '{}'", s));
  }
  if (nb != static_cast<int>(grid.blocks.size()))
    fail(fmt::format("{} block(s) in the map file, the grid has {}", nb, grid.blocks.size()));
  std::vector<AxisMap> maps(static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b) {
    if (!next_line(s)) fail("unexpected end of file in the block list");
    std::istringstream is(s);
    int id, I, J, K;
    if (!(is >> id >> I >> J >> K)) fail(fmt::format("expected 'block idim jdim kdim', got '{}'", s));
    if (id < 1 || id > nb) fail(fmt::format("block number {} outside 1..{}", id, nb));
    const Block& gb = grid.blocks[static_cast<std::size_t>(id - 1)];
    AxisMap m;
    if (I == gb.ni && J == gb.nj && K == gb.nk) {
      m.perm = {0, 1, 2};
    } else if (gb.nk == 2 && I == 2 && J == gb.ni && K == gb.nj) {
      m.perm = {2, 0, 1};  // TMR 2-D convention: NMF I is the span
    } else {
      fail(fmt::format("block {} is {} x {} x {} in the map file but {} x {} x {} in the grid", id, I, J, K, gb.ni,
                       gb.nj, gb.nk));
    }
    maps[static_cast<std::size_t>(id - 1)] = m;
  }
  std::vector<BoundaryPatch> patches;
  while (next_line(s)) {
    std::istringstream is(s);
    std::string type;
    is >> std::ws;
    if (is.peek() == '\'' || is.peek() == '"') {
      const char q = static_cast<char>(is.get());
      std::getline(is, type, q);
    } else {
      is >> type;
    }
    bool known = false;
    const BcType bc = nmf_type(type, known);
    if (!known)
      fail(fmt::format("unknown boundary type '{}' (expected one-to-one, periodic, farfield*, symmetry*, "
                       "viscous*/inviscid*/*solid*/tangency, extrapolate/outflow)", type));
    NmfRange r;
    if (!(is >> r.block >> r.face >> r.s1 >> r.e1 >> r.s2 >> r.e2))
      fail(fmt::format("'{}': expected 'B F S1 E1 S2 E2' after the type", type));
    auto check = [&](const NmfRange& q) {
      if (q.block < 1 || q.block > nb) fail(fmt::format("block {} outside 1..{}", q.block, nb));
      if (q.face < 1 || q.face > 6) fail(fmt::format("face {} outside 1..6", q.face));
      const Block& gb = grid.blocks[static_cast<std::size_t>(q.block - 1)];
      const auto& m = maps[static_cast<std::size_t>(q.block - 1)];
      const std::array<int, 3> ours{gb.ni, gb.nj, gb.nk};
      std::array<int, 3> nmf_dims{};
      for (int a = 0; a < 3; ++a) nmf_dims[a] = ours[m.perm[a]];
      const int a = nmf_face_axis(q.face);
      const int n1 = nmf_dims[(a + 1) % 3], n2 = nmf_dims[(a + 2) % 3];
      for (int v : {q.s1, q.e1})
        if (v < 1 || v > n1) fail(fmt::format("index {} outside 1..{} on face {} of block {}", v, n1, q.face, q.block));
      for (int v : {q.s2, q.e2})
        if (v < 1 || v > n2) fail(fmt::format("index {} outside 1..{} on face {} of block {}", v, n2, q.face, q.block));
    };
    check(r);
    BoundaryPatch p;
    p.block = r.block - 1;
    p.type = bc;
    p.family = lower(type);
    int sw_own = 0;
    const Block& gb = grid.blocks[static_cast<std::size_t>(p.block)];
    convert(r, maps[static_cast<std::size_t>(p.block)], gb, p.face, p.begin, p.end, sw_own);
    for (int t = 0; t < 2; ++t)
      if (p.begin[t] > p.end[t]) fail("the patch's own ranges must run forwards (S <= E)");
    if (bc == BcType::Connection || bc == BcType::Periodic) {
      NmfRange d;
      std::string swap;
      if (!(is >> d.block >> d.face >> d.s1 >> d.e1 >> d.s2 >> d.e2 >> swap))
        fail(fmt::format("'{}': expected 'B2 F2 S1 E1 S2 E2 swap' for the donor", type));
      check(d);
      const std::string sw = lower(swap);
      if (sw != "true" && sw != "false") fail(fmt::format("swap must be true or false, got '{}'", swap));
      int sw_donor = 0;
      const Block& db = grid.blocks[static_cast<std::size_t>(d.block - 1)];
      p.donor_block = d.block - 1;
      convert(d, maps[static_cast<std::size_t>(p.donor_block)], db, p.donor_face, p.donor_begin, p.donor_end,
              sw_donor);
      // Our swap: NMF swap, changed by each side's reordering of its directions.
      p.swap = (sw == "true") != ((sw_own != 0) != (sw_donor != 0));
      if (p.type == BcType::Connection) p.family = "one-to-one";
      patches.push_back(p);
      patches.push_back(mirror_connection(p));
      continue;
    }
    // The span faces of a one-layer 2-D block are TwoD whatever the file says.
    if (gb.nk == 2 && face_axis(p.face) == 2) p.type = BcType::TwoD;
    patches.push_back(p);
  }
  return patches;
}

std::vector<BoundaryPatch> detect_c_mesh_patches(const Grid& grid, BcType wall_bc, double tol) {
  if (grid.blocks.size() != 1 || grid.blocks[0].nk != 2)
    throw GridError("automatic boundary detection needs a single-block 2-D grid; give an nmf file");
  const Block& b = grid.blocks[0];
  const int ni = b.ni, nj = b.nj;
  auto dist = [&](int i0, int j0, int i1, int j1) {
    const auto a = b.node(i0, j0, 0), c = b.node(i1, j1, 0);
    return std::hypot(b.x[a] - b.x[c], b.y[a] - b.y[c]);
  };
  double hmin = 1e300;
  for (int i = 0; i + 1 < ni; ++i) {
    const double d = dist(i, 0, i + 1, 0);
    if (d > 0) hmin = std::min(hmin, d);
  }
  const double eps = tol * hmin;
  std::vector<BoundaryPatch> out;
  auto add = [&](Face f, std::array<int, 2> beg, std::array<int, 2> end, BcType t, const std::string& fam) {
    BoundaryPatch p;
    p.face = f;
    p.begin = beg;
    p.end = end;
    p.type = t;
    p.family = fam;
    out.push_back(p);
    return out.size() - 1;
  };
  // O-grid: the i = 0 and i = ni-1 lines coincide.
  bool o_grid = true;
  for (int j = 0; j < nj && o_grid; ++j) o_grid = dist(0, j, ni - 1, j) <= eps;
  if (o_grid) {
    BoundaryPatch c;
    c.face = Face::IMin;
    c.begin = {0, 0};
    c.end = {nj - 1, 1};
    c.type = BcType::Connection;
    c.family = "periodic_cut";
    c.donor_face = Face::IMax;
    c.donor_block = 0;
    c.donor_begin = {0, 0};
    c.donor_end = {nj - 1, 1};
    out.push_back(c);
    out.push_back(mirror_connection(c));
    add(Face::JMin, {0, 0}, {ni - 1, 1}, wall_bc, "wall");
    add(Face::JMax, {0, 0}, {ni - 1, 1}, BcType::FarField, "farfield");
  } else {
    int w = 0;  // wake-cut nodes: i = 0..w-1 coincide with ni-1..ni-w
    while (w < ni / 2 && dist(w, 0, ni - 1 - w, 0) <= eps) ++w;
    if (w < 2 || w >= ni / 2)
      throw GridError(fmt::format(
          "automatic boundary detection: the {} x {} grid is neither a C-grid (no coincident wake-cut nodes on j = 0) "
          "nor an O-grid; give an nmf file", ni, nj));
    BoundaryPatch c;
    c.face = Face::JMin;
    c.begin = {0, 0};
    c.end = {w - 1, 1};
    c.type = BcType::Connection;
    c.family = "wake_cut";
    c.donor_block = 0;
    c.donor_face = Face::JMin;
    c.donor_begin = {ni - 1, 0};
    c.donor_end = {ni - w, 1};
    out.push_back(c);
    out.push_back(mirror_connection(c));
    add(Face::JMin, {w - 1, 0}, {ni - w, 1}, wall_bc, "wall");
    add(Face::JMax, {0, 0}, {ni - 1, 1}, BcType::FarField, "farfield");
    add(Face::IMin, {0, 0}, {nj - 1, 1}, BcType::FarField, "farfield");
    add(Face::IMax, {0, 0}, {nj - 1, 1}, BcType::FarField, "farfield");
  }
  add(Face::KMin, {0, 0}, {ni - 1, nj - 1}, BcType::TwoD, "span");
  add(Face::KMax, {0, 0}, {ni - 1, nj - 1}, BcType::TwoD, "span");
  return out;
}

std::vector<BoundaryPatch> parse_boundary_list(const std::string& text, const Grid& grid, BcType wall_bc,
                                               bool c_cut) {
  std::vector<BoundaryPatch> out;
  if (c_cut) {
    for (const auto& p : detect_c_mesh_patches(grid, wall_bc))
      if (p.type == BcType::Connection) out.push_back(p);
  }
  std::stringstream all(text);
  std::string entry;
  while (std::getline(all, entry, ',')) {
    std::istringstream is(entry);
    std::vector<std::string> w;
    for (std::string t; is >> t;) w.push_back(lower(t));
    if (w.empty()) continue;
    auto fail = [&](const std::string& why) -> void {
      throw ConfigError(fmt::format("mesh.boundaries: entry '{}': {}", entry, why));
    };
    std::size_t k = 0;
    int block = 0;
    if (w[0].size() > 1 && w[0][0] == 'b' && std::isdigit(static_cast<unsigned char>(w[0][1]))) {
      block = std::atoi(w[0].c_str() + 1) - 1;
      ++k;
    }
    if (block < 0 || block >= static_cast<int>(grid.blocks.size()))
      fail(fmt::format("block {} outside 1..{}", block + 1, grid.blocks.size()));
    const Block& b = grid.blocks[static_cast<std::size_t>(block)];
    static const char* names[] = {"imin", "imax", "jmin", "jmax", "kmin", "kmax"};
    if (k >= w.size()) fail("missing face");
    int f = -1;
    for (int m = 0; m < 6; ++m)
      if (w[k] == names[m]) f = m;
    if (f < 0) fail(fmt::format("'{}' is not a face (imin, imax, jmin, jmax, kmin, kmax)", w[k]));
    ++k;
    BoundaryPatch p;
    p.block = block;
    p.face = static_cast<Face>(f);
    const auto ta = face_tangential_axes(p.face);
    const std::array<int, 3> n{b.ni, b.nj, b.nk};
    p.begin = {0, 0};
    p.end = {n[ta[0]] - 1, n[ta[1]] - 1};
    for (int t = 0; t < 2 && k < w.size() && std::isdigit(static_cast<unsigned char>(w[k][0])); ++t, ++k) {
      int lo = 0, hi = 0;
      char dash = 0;
      std::istringstream rs(w[k]);
      if (!(rs >> lo >> dash >> hi) || dash != '-' || lo < 1 || hi < lo || hi > n[ta[t]])
        fail(fmt::format("range '{}' must be A-B with 1 <= A <= B <= {}", w[k], n[ta[t]]));
      p.begin[t] = lo - 1;
      p.end[t] = hi - 1;
    }
    if (k + 1 != w.size()) fail("expected '[bN] FACE [A-B [C-D]] TYPE'");
    const std::string& type = w[k];
    if (type == "inviscid_wall") p.type = BcType::InviscidWall;
    else if (type == "viscous_wall") p.type = BcType::ViscousWall;
    else if (type == "wall") p.type = wall_bc;
    else if (type == "farfield") p.type = BcType::FarField;
    else if (type == "symmetry") p.type = BcType::Symmetry;
    else if (type == "extrapolate") p.type = BcType::Extrapolate;
    else if (type == "outflow") p.type = BcType::PressureOutflow;
    else fail(fmt::format("unknown type '{}' (inviscid_wall, viscous_wall, wall, farfield, symmetry, extrapolate, "
                          "outflow)", type));
    p.family = type == "wall" || type == "inviscid_wall" || type == "viscous_wall" ? "wall" : type;
    out.push_back(p);
  }
  for (std::size_t bi = 0; bi < grid.blocks.size(); ++bi) {
    const Block& b = grid.blocks[bi];
    if (b.nk != 2) continue;
    const bool listed = std::any_of(out.begin(), out.end(), [&](const BoundaryPatch& p) {
      return p.block == static_cast<int>(bi) && face_axis(p.face) == 2;
    });
    if (listed) continue;
    for (Face f : {Face::KMin, Face::KMax}) {
      BoundaryPatch p;
      p.block = static_cast<int>(bi);
      p.face = f;
      p.end = {b.ni - 1, b.nj - 1};
      p.type = BcType::TwoD;
      p.family = "span";
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace rotorflow::grid
