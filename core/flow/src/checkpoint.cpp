// Binary checkpoints of the flow state (and the drivers' records), written
// atomically (core/framework write_file_atomic) and checked on reading.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "rotorflow/core/output.hpp"
#include "rotorflow/flow/flow_solver.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/input_file.hpp"

namespace rotorflow::flow {

namespace {
// Format 2: magic, fingerprint of what must match (grid, equations), checksum
// of the payload, payload. Format 1 (no fingerprint, no checksum) is refused.
constexpr char kMagic[] = "ROTORFLOW-CHECKPOINT-2\n";
constexpr char kMagicV1[] = "ROTORFLOW-CHECKPOINT-1\n";
constexpr std::size_t kHeader = sizeof(kMagic) - 1 + 2 * sizeof(std::uint64_t);
// FNV-1a, 64 bit: the checksum of the payload and the fingerprint's hash.
struct Fnv1a {
  std::uint64_t h = 1469598103934665603ull;
  void add_bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  }
  void add(std::uint64_t x) { add_bytes(&x, sizeof x); }
  void add_text(const char* t) { add_bytes(t, std::strlen(t) + 1); }
  std::uint64_t value() const { return h; }
};

template <class T>
void put_raw(std::string& s, const T* p, std::size_t n) {
  s.append(reinterpret_cast<const char*>(p), n * sizeof(T));
}
}  // namespace

void FlowSolver::save_checkpoint(const std::filesystem::path& path, const std::vector<double>& extra,
                                 const std::vector<double>* aux) const {
  write_file_atomic(path, checkpoint_bytes(extra, aux));
}

std::vector<double> FlowSolver::load_checkpoint(const std::filesystem::path& path, std::vector<double>* aux) {
  // Not a regular file (a FIFO, a directory, /dev/zero): refused before opening.
  require_regular_file(path, "checkpoint");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot open checkpoint", path.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return restore_checkpoint_bytes(ss.str(), path.string(), aux);
}

std::uint64_t grid_fingerprint(const grid::Grid& grid) {
  // Block sizes, node coordinates (bit patterns) and boundary patches.
  Fnv1a h;
  h.add(grid.blocks.size());
  for (const auto& b : grid.blocks) {
    h.add(static_cast<std::uint64_t>(b.ni));
    h.add(static_cast<std::uint64_t>(b.nj));
    h.add(static_cast<std::uint64_t>(b.nk));
    h.add_bytes(b.x.data(), b.x.size() * sizeof(double));
    h.add_bytes(b.y.data(), b.y.size() * sizeof(double));
    h.add_bytes(b.z.data(), b.z.size() * sizeof(double));
  }
  for (const auto& p : grid.patches) {
    const std::int64_t v[11] = {p.block, static_cast<int>(p.face), static_cast<int>(p.type), p.begin[0], p.begin[1],
                                p.end[0], p.end[1], p.donor_block, static_cast<int>(p.donor_face),
                                p.donor_begin[0], p.donor_end[0]};
    h.add_bytes(v, sizeof v);
  }
  return h.value();
}

std::uint64_t FlowSolver::fingerprint() const {
  // The grid (fingerprinted at construction) and the equations: Euler or
  // thin-layer Navier-Stokes, the turbulence model's transport variables.
  // Not in it on purpose: Mach number, incidence, Reynolds number and the
  // numerics (flux scheme, CFL): restarting a sweep point from its neighbour,
  // or a second-order run from a first-order one, is common practice.
  Fnv1a h;
  h.add(grid_fingerprint_);
  h.add(static_cast<std::uint64_t>(visc_ ? 1 : 0));
  h.add(static_cast<std::uint64_t>(visc_ ? visc_->transport_equations : 0));
  if (visc_)
    for (const auto& v : visc_->variables) h.add_text(v.name);
  return h.value();
}

std::string FlowSolver::checkpoint_bytes(const std::vector<double>& extra, const std::vector<double>* aux) const {
  std::string s;
  const std::int64_t nb = static_cast<std::int64_t>(blocks_.size());
  put_raw(s, &nb, 1);
  std::vector<double> buf;
  for (const auto& b : blocks_) {
    const BlockLayout& L = b.m.layout;
    const std::int64_t dims[3] = {L.ci, L.cj, L.ck};
    put_raw(s, dims, 3);
    for (int v = 0; v < 5; ++v) {
      buf.clear();
      for (int k = 0; k < L.ck; ++k)
        for (int j = 0; j < L.cj; ++j)
          for (int i = 0; i < L.ci; ++i) buf.push_back(b.q[v][L.idx(i, j, k)]);
      put_raw(s, buf.data(), buf.size());
    }
  }
  put_raw(s, &vortex_cl_, 1);
  const std::int64_t ne = static_cast<std::int64_t>(extra.size());
  put_raw(s, &ne, 1);
  put_raw(s, extra.data(), extra.size());
  // Time-accurate runs: q^n, q^{n-1} and the driver's auxiliary record.
  const std::int64_t levels = ptime_.active ? 2 : 0;
  put_raw(s, &levels, 1);
  for (const auto& b : blocks_) {
    if (!levels) break;
    const BlockLayout& L = b.m.layout;
    for (const auto* lev : {&b.qn, &b.qnm1})
      for (int v = 0; v < 5; ++v) {
        buf.clear();
        for (int k = 0; k < L.ck; ++k)
          for (int j = 0; j < L.cj; ++j)
            for (int i = 0; i < L.ci; ++i) buf.push_back((*lev)[v][L.idx(i, j, k)]);
        put_raw(s, buf.data(), buf.size());
      }
  }
  const std::int64_t na = aux ? static_cast<std::int64_t>(aux->size()) : 0;
  put_raw(s, &na, 1);
  if (aux) put_raw(s, aux->data(), aux->size());
  if (visc_) save_transport(s);
  Fnv1a sum;
  sum.add_bytes(s.data(), s.size());
  std::string out(kMagic);
  const std::uint64_t head[2] = {fingerprint(), sum.value()};
  put_raw(out, head, 2);
  out += s;
  return out;
}

std::vector<double> FlowSolver::restore_checkpoint_bytes(const std::string& s, const std::string& name,
                                                         std::vector<double>* aux) {
  std::size_t pos = 0;
  auto fail = [&](const std::string& why) {
    throw IoError(fmt::format("{}: not a checkpoint of this case ({})", name, why));
  };
  auto get = [&](void* dst, std::size_t bytes) {
    if (bytes == 0) return;  // an empty record: dst may be null (UBSan, memcpy)
    if (bytes > s.size() - pos) fail("file too short");
    std::memcpy(dst, s.data() + pos, bytes);
    pos += bytes;
  };
  // Doubles left in the file: record lengths are checked against it before
  // anything is allocated.
  auto doubles_left = [&] { return (s.size() - pos) / sizeof(double); };
  if (s.compare(0, sizeof(kMagicV1) - 1, kMagicV1) == 0)
    throw IoError(fmt::format("{}: a checkpoint of format 1 (without fingerprint and checksum, written before "
                              "2026-12-25): not trusted; rerun from the start",
                              name));
  if (s.size() < kHeader || s.compare(0, sizeof(kMagic) - 1, kMagic) != 0) fail("bad header");
  std::uint64_t head[2];
  std::memcpy(head, s.data() + sizeof(kMagic) - 1, sizeof head);
  Fnv1a sum;
  sum.add_bytes(s.data() + kHeader, s.size() - kHeader);
  if (sum.value() != head[1])
    throw IoError(fmt::format("{}: checksum mismatch: the checkpoint is corrupted or truncated", name));
  if (head[0] != fingerprint())
    throw IoError(fmt::format("{}: a checkpoint of another case: its grid or its equations (Euler / viscous, "
                              "turbulence transport variables) differ from this case's",
                              name));
  line_stale_ = true;
  pos = kHeader;
  std::int64_t nb = 0;
  get(&nb, sizeof nb);
  if (nb != static_cast<std::int64_t>(blocks_.size()))
    fail(fmt::format("{} blocks, the grid has {}", nb, blocks_.size()));
  const double g = flow_.gamma;
  // Read and checked before any of the solver's state changes: a refused
  // checkpoint leaves the solver as it was.
  std::vector<std::array<std::vector<double>, 5>> q(blocks_.size());
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    const BlockLayout& L = blocks_[bi].m.layout;
    std::int64_t dims[3];
    get(dims, sizeof dims);
    if (dims[0] != L.ci || dims[1] != L.cj || dims[2] != L.ck)
      fail(fmt::format("block of {}x{}x{} cells, the grid has {}x{}x{}", dims[0], dims[1], dims[2], L.ci, L.cj,
                       L.ck));
    for (int v = 0; v < 5; ++v) {
      q[bi][v].resize(L.cell_count());
      get(q[bi][v].data(), L.cell_count() * sizeof(double));
    }
    for (std::size_t n = 0; n < L.cell_count(); ++n) {
      const State w = to_primitive({q[bi][0][n], q[bi][1][n], q[bi][2][n], q[bi][3][n], q[bi][4][n]}, g);
      // A state the solver would never have saved: refused, not run.
      if (!(w[0] > 0.0) || !(w[4] > 0.0) || !std::isfinite(w[0] + w[1] + w[2] + w[3] + w[4]))
        fail(fmt::format("block {} cell ({}, {}, {}): density {} and pressure {} are not a physical state", bi,
                         n % L.ci, (n / L.ci) % L.cj, n / (static_cast<std::size_t>(L.ci) * L.cj), w[0], w[4]));
    }
  }
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    BlockData& b = blocks_[bi];
    const BlockLayout& L = b.m.layout;
    std::size_t n = 0;
    for (int k = 0; k < L.ck; ++k)
      for (int j = 0; j < L.cj; ++j)
        for (int i = 0; i < L.ci; ++i, ++n) {
          const std::size_t c = L.idx(i, j, k);
          for (int v = 0; v < 5; ++v) b.q[v][c] = q[bi][v][n];
          const State w = to_primitive({b.q[0][c], b.q[1][c], b.q[2][c], b.q[3][c], b.q[4][c]}, g);
          for (int v = 0; v < 5; ++v) b.w[v][c] = w[v];
        }
  }
  double vortex_cl = 0.0;
  get(&vortex_cl, sizeof vortex_cl);
  if (!std::isfinite(vortex_cl)) fail("non-finite far-field vortex lift coefficient");
  vortex_cl_ = vortex_cl;
  std::int64_t ne = 0;
  get(&ne, sizeof ne);
  // (The steady driver's record holds its force window: 3 values per iteration.)
  if (ne < 0 || static_cast<std::uint64_t>(ne) > doubles_left()) fail("bad driver record");
  std::vector<double> extra(static_cast<std::size_t>(ne));
  get(extra.data(), extra.size() * sizeof(double));
  for (double x : extra)
    if (!std::isfinite(x)) fail("non-finite value in the driver record");
  if (aux) aux->clear();
  if (pos == s.size()) {  // steady checkpoint (or written before time levels existed)
    if (aux) fail("no time levels (a steady checkpoint)");
    return extra;
  }
  std::int64_t levels = 0;
  get(&levels, sizeof levels);
  if (levels != 0 && levels != 2) fail("bad time-level record");
  has_levels_ = has_levels_ || levels == 2;
  for (auto& b : blocks_) {
    if (!levels) break;
    const BlockLayout& L = b.m.layout;
    for (auto* lev : {&b.qn, &b.qnm1})
      for (int v = 0; v < 5; ++v) {
        (*lev)[v].assign(L.padded_size(), 0.0);
        for (int k = 0; k < L.ck; ++k)
          for (int j = 0; j < L.cj; ++j)
            for (int i = 0; i < L.ci; ++i) get(&(*lev)[v][L.idx(i, j, k)], sizeof(double));
      }
  }
  std::int64_t na = 0;
  get(&na, sizeof na);
  if (na < 0 || static_cast<std::uint64_t>(na) > doubles_left()) fail("bad auxiliary record");
  std::vector<double> a(static_cast<std::size_t>(na));
  get(a.data(), a.size() * sizeof(double));
  if (aux) {
    if (!levels) fail("no time levels (a steady checkpoint)");
    *aux = std::move(a);
  }
  if (visc_) load_transport(s, pos, name);
  return extra;
}

namespace {
constexpr char kTransportMagic[] = "TRANSPORT";
constexpr char kTransportLevelsMagic[] = "TRANSPORT-LEVELS";  // nu^n, nu^{n-1} of time-accurate runs
}

void FlowSolver::save_transport(std::string& s) const {
  // Record: magic, equation count, then the interior cells of each block and equation.
  s.append(kTransportMagic, sizeof kTransportMagic - 1);
  const std::int64_t ne = visc_->transport_equations;
  s.append(reinterpret_cast<const char*>(&ne), sizeof ne);
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    const BlockLayout& L = blocks_[bi].m.layout;
    for (int e = 0; e < ne; ++e) {
      const double* q = visc_->blocks[bi].transport[e].data();
      for (int k = 0; k < L.ck; ++k)
        for (int j = 0; j < L.cj; ++j)
          s.append(reinterpret_cast<const char*>(q + L.idx(0, j, k)), sizeof(double) * L.ci);
    }
  }
  // Time-accurate runs: the transport variables at t^n and t^{n-1}.
  if (!ptime_.active || ne == 0) return;
  s.append(kTransportLevelsMagic, sizeof kTransportLevelsMagic - 1);
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    const BlockLayout& L = blocks_[bi].m.layout;
    for (int e = 0; e < ne; ++e)
      for (const auto* lev : {&visc_->blocks[bi].transport_n[e], &visc_->blocks[bi].transport_nm1[e]}) {
        const double* q = lev->data();
        for (int k = 0; k < L.ck; ++k)
          for (int j = 0; j < L.cj; ++j)
            s.append(reinterpret_cast<const char*>(q + L.idx(0, j, k)), sizeof(double) * L.ci);
      }
  }
}

void FlowSolver::load_transport(const std::string& s, std::size_t& pos, const std::string& name) {
  auto fail = [&](const std::string& why) {
    throw IoError(fmt::format("{}: not a checkpoint of this case ({})", name, why));
  };
  const std::size_t m = sizeof kTransportMagic - 1;
  if (pos + m + 8 > s.size() || s.compare(pos, m, kTransportMagic) != 0) {
    if (visc_->transport_equations > 0) fail("no turbulence transport variables");
    return;
  }
  pos += m;
  std::int64_t ne = 0;
  std::memcpy(&ne, s.data() + pos, sizeof ne);
  pos += sizeof ne;
  if (ne != visc_->transport_equations)
    fail(fmt::format("{} turbulence transport equations, the model has {}", ne, visc_->transport_equations));
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    const BlockLayout& L = blocks_[bi].m.layout;
    for (int e = 0; e < ne; ++e) {
      double* q = visc_->blocks[bi].transport[e].data();
      for (int k = 0; k < L.ck; ++k)
        for (int j = 0; j < L.cj; ++j) {
          const std::size_t bytes = sizeof(double) * L.ci;
          if (pos + bytes > s.size()) fail("file too short (transport variables)");
          std::memcpy(q + L.idx(0, j, k), s.data() + pos, bytes);
          pos += bytes;
        }
    }
  }
  const std::size_t ml = sizeof kTransportLevelsMagic - 1;
  if (pos + ml > s.size() || s.compare(pos, ml, kTransportLevelsMagic) != 0) return;
  pos += ml;
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    const BlockLayout& L = blocks_[bi].m.layout;
    ViscousBlock& vb = visc_->blocks[bi];
    for (int e = 0; e < ne; ++e)
      for (auto* lev : {&vb.transport_n[e], &vb.transport_nm1[e]}) {
        lev->assign(L.padded_size(), visc_->variables[e].freestream);
        for (int k = 0; k < L.ck; ++k)
          for (int j = 0; j < L.cj; ++j) {
            const std::size_t bytes = sizeof(double) * L.ci;
            if (pos + bytes > s.size()) fail("file too short (transport time levels)");
            std::memcpy(lev->data() + L.idx(0, j, k), s.data() + pos, bytes);
            pos += bytes;
          }
      }
  }
}

}  // namespace rotorflow::flow
