// Blade C-H mesh: validity (positive volumes, every face covered once) for the
// Caradonna-Tung and UH-60A planforms, the sections recovered from the wall
// nodes against the planform (chord, twist, quarter-chord position), the
// blending, the closed tip, the frame, the quality report, the writers and the
// case-file blocks.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "rotorflow/grid/blade_mesh.hpp"
#include "rotorflow/grid/blade_mesh_params.hpp"
#include "rotorflow/grid/plot3d.hpp"
#include "rotorflow/sdk/errors.hpp"

using namespace rotorflow;
using namespace rotorflow::grid;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(ROTORFLOW_SHARED_DIR) / "data";

BladeMeshOptions coarse() {
  BladeMeshOptions o;
  o.wrap = 65;
  o.normal = 17;
  o.span = 17;
  o.tip_span = 6;
  o.farfield_chords = 8;
  o.wall_spacing = 5e-3;
  return o;
}

const BoundaryPatch& patch(const Grid& g, const std::string& family, Face f) {
  for (const auto& p : g.patches)
    if (p.family == family && p.face == f) return p;
  throw std::runtime_error("no patch " + family);
}

struct Pt {
  double x, y, z;
};
Pt node(const Block& b, int i, int j, int k) {
  const auto n = b.node(i, j, k);
  return {b.x[n], b.y[n], b.z[n]};
}

// Chord, twist and quarter chord of plane k recovered from the wall nodes: LE =
// the middle wrap node, TE = the first wall node (the closed trailing edge).
struct Station {
  double chord, twist_deg, x_qc, y_qc;
};
Station recover(const Grid& g, int k) {
  const Block& b = g.blocks[0];
  const int te = patch(g, "wall", Face::JMin).begin[0], le = (b.ni - 1) / 2;
  const Pt l = node(b, le, 0, k), t = node(b, te, 0, k);
  return {std::hypot(t.x - l.x, t.y - l.y), std::atan2(l.y - t.y, t.x - l.x) * 180 / M_PI, l.x + 0.25 * (t.x - l.x),
          l.y + 0.25 * (t.y - l.y)};
}

// The same from the planform: the normalised section's own LE and TE (trailing
// edge closed at the base mid point), scaled, twisted and offset as the mesh is.
Station expected(const BladePlanform& p, double r) {
  const AirfoilCoordinates s = p.section(r);
  const std::size_t le = (s.size() - 1) / 2;
  const double c = p.chord.at(r), tw = p.twist_deg.at(r) * M_PI / 180;
  const double lx = s.x[le], ly = s.y[le], tx = 0.5 * (s.x.front() + s.x.back()), ty = 0.5 * (s.y.front() + s.y.back());
  auto map = [&](double x, double y) {  // nose-up about the quarter chord, then the offsets
    const double u = (x - 0.25) * c, v = y * c;
    return std::array<double, 2>{std::cos(tw) * u + std::sin(tw) * v + p.sweep.at(r),
                                 -std::sin(tw) * u + std::cos(tw) * v + p.droop.at(r)};
  };
  const auto L = map(lx, ly), T = map(tx, ty);
  return {std::hypot(T[0] - L[0], T[1] - L[1]), std::atan2(L[1] - T[1], T[0] - L[0]) * 180 / M_PI,
          L[0] + 0.25 * (T[0] - L[0]), L[1] + 0.25 * (T[1] - L[1])};
}

void expect_stations_match(const Grid& g, const BladePlanform& p, const BladeSpanLayout& L, double tol_chord) {
  double worst_c = 0, worst_t = 0, worst_q = 0;
  for (int k = L.k_root; k <= L.k_tip; ++k) {
    const Station m = recover(g, k), e = expected(p, L.radius[k]);
    const double c = p.chord.at(L.radius[k]);
    worst_c = std::max(worst_c, std::abs(m.chord - e.chord) / c);
    worst_t = std::max(worst_t, std::abs(m.twist_deg - e.twist_deg));
    worst_q = std::max({worst_q, std::abs(m.x_qc - e.x_qc) / c, std::abs(m.y_qc - e.y_qc) / c});
    EXPECT_NEAR(m.chord, e.chord, tol_chord * c) << "k " << k;
    EXPECT_NEAR(m.twist_deg, e.twist_deg, 1e-4) << "k " << k;
    EXPECT_NEAR(m.x_qc, e.x_qc, tol_chord * c) << "k " << k;
    EXPECT_NEAR(m.y_qc, e.y_qc, tol_chord * c) << "k " << k;
    EXPECT_NEAR(node(g.blocks[0], 0, 0, k).z, L.z[k], 1e-12);
  }
  std::printf("%s: stations recovered from the wall: chord %.2e c, twist %.2e deg, quarter chord %.2e c\n",
              p.name.c_str(), worst_c, worst_t, worst_q);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST(BladeMesh, CaradonnaTungCoarseIsValidInTheRotorFrame) {
  const BladePlanform p = caradonna_tung_planform(0.2);
  const BladeMeshOptions o = coarse();
  const auto t0 = std::chrono::steady_clock::now();
  const Grid g = make_blade_ch_mesh(p, o);  // checks coverage and volumes itself
  std::printf("Caradonna-Tung %dx%dx%d: %.3f s\n", g.blocks[0].ni, g.blocks[0].nj, g.blocks[0].nk, seconds_since(t0));
  ASSERT_EQ(g.blocks.size(), 1u);
  const Block& b = g.blocks[0];
  EXPECT_EQ(b.ni, 65);
  EXPECT_EQ(b.nj, 17);
  EXPECT_EQ(b.nk, 23);
  EXPECT_NO_THROW(check_boundary_coverage(g));
  EXPECT_NO_THROW(check_cell_volumes(g));
  const BladeSpanLayout L = blade_span_layout(p, o);
  EXPECT_EQ(L.k_root, 0);
  EXPECT_EQ(L.k_tip, 16);
  EXPECT_EQ(L.k_wall_end, 16 + o.tip_cap_sections);
  // Frame: the blade from z = r_root to z = R, quarter chord at x = y = 0
  // (untwisted, unswept), upper surface +y, LE at -c/4.
  EXPECT_DOUBLE_EQ(node(b, 0, 0, L.k_root).z, 0.2);
  EXPECT_DOUBLE_EQ(node(b, 0, 0, L.k_tip).z, 1.143);
  const int le = (b.ni - 1) / 2, te = patch(g, "wall", Face::JMin).begin[0];
  for (int k : {L.k_root, 8, L.k_tip}) {
    EXPECT_NEAR(node(b, le, 0, k).x, -0.25 * 0.1905, 1e-4);
    EXPECT_NEAR(node(b, le, 0, k).y, 0.0, 1e-9);
    EXPECT_NEAR(node(b, te, 0, k).x, 0.75 * 0.1905, 5e-4);
    EXPECT_GT(node(b, (le + b.ni - te) / 2, 0, k).y, 0.01);  // upper surface, mid chord
    EXPECT_LT(node(b, (le + te) / 2, 0, k).y, -0.01);        // lower surface
  }
  expect_stations_match(g, p, L, 1e-6);
  // Patches.
  EXPECT_EQ(patch(g, "root", Face::KMin).type, BcType::Symmetry);
  EXPECT_EQ(patch(g, "farfield", Face::KMax).type, BcType::FarField);
  EXPECT_EQ(patch(g, "wall", Face::JMin).end[1], L.k_wall_end);
  EXPECT_EQ(patch(g, "tip_cut", Face::JMin).type, BcType::Connection);
  EXPECT_EQ(patch(g, "wake_cut", Face::JMin).end[1], b.nk - 1);
  // Far field beyond the tip: farfield_chords reference chords.
  EXPECT_NEAR(node(b, 0, 0, b.nk - 1).z, 1.143 + 8 * 0.1905, 1e-12);
}

TEST(BladeMesh, TipIsClosedAndTheCollapsedPlaneIsACut) {
  const BladePlanform p = caradonna_tung_planform(0.2);
  const BladeMeshOptions o = coarse();
  const Grid g = make_blade_ch_mesh(p, o);
  const BladeSpanLayout L = blade_span_layout(p, o);
  const Block& b = g.blocks[0];
  const auto& wall = patch(g, "wall", Face::JMin);
  const int i0 = wall.begin[0], i1 = wall.end[0];
  auto max_gap = [&](int k) {
    double d = 0;
    for (int i = i0; i <= i1; ++i) {
      const Pt a = node(b, i, 0, k), c = node(b, b.ni - 1 - i, 0, k);
      d = std::max(d, std::hypot(a.x - c.x, a.y - c.y, a.z - c.z));
    }
    return d;
  };
  // Full thickness at the tip, smaller on the cap, zero (bit for bit) outboard.
  const double t_tip = max_gap(L.k_tip);
  EXPECT_NEAR(t_tip, 0.12 * 0.1905, 0.005 * 0.1905);
  EXPECT_LT(max_gap(L.k_tip + 1), t_tip);
  EXPECT_GT(max_gap(L.k_tip + 1), 0.5 * t_tip);
  for (int k = L.k_wall_end; k < b.nk; ++k) EXPECT_EQ(max_gap(k), 0.0) << "k " << k;
  // The tip cut covers the airfoil part of j = 0 outboard of the closed section
  // from both sides; with the wall and the wake cut every face once.
  int cuts = 0;
  for (const auto& q : g.patches)
    if (q.family == "tip_cut") {
      ++cuts;
      EXPECT_EQ(q.begin[1], L.k_wall_end);
      EXPECT_EQ(q.end[1], b.nk - 1);
    }
  EXPECT_EQ(cuts, 2);
  EXPECT_NO_THROW(check_boundary_coverage(g, 1e-14));
  // Removing the cut leaves faces uncovered: the check sees it.
  Grid open = g;
  std::erase_if(open.patches, [](const BoundaryPatch& q) { return q.family == "tip_cut"; });
  EXPECT_THROW(check_boundary_coverage(open), GridError);
}

TEST(BladeMesh, Uh60aCoarseMatchesThePlanformAndBlends) {
  const BladePlanform p = read_planform_tables(kData / "uh60a", kData / "airfoils");
  BladeMeshOptions o = coarse();
  o.span = 17;
  o.wall_spacing = 4e-3;
  const auto t0 = std::chrono::steady_clock::now();
  const Grid g = make_blade_ch_mesh(p, o);
  std::printf("UH-60A %dx%dx%d: %.3f s\n", g.blocks[0].ni, g.blocks[0].nj, g.blocks[0].nk, seconds_since(t0));
  EXPECT_NO_THROW(check_boundary_coverage(g));
  EXPECT_NO_THROW(check_cell_volumes(g));
  const BladeSpanLayout L = blade_span_layout(p, o);
  expect_stations_match(g, p, L, 1e-6);
  // Nose-up twist: at the root (9.8 deg) the LE is above the TE.
  const Block& blk = g.blocks[0];
  const int i_le = (blk.ni - 1) / 2, i_te = patch(g, "wall", Face::JMin).begin[0];
  EXPECT_GT(node(blk, i_le, 0, L.k_root).y - node(blk, i_te, 0, L.k_root).y, 0.15 * p.chord.at(p.root_cutout));
  EXPECT_NEAR(recover(g, L.k_root).twist_deg, 9.8035, 0.5);
  // The swept tip: the tip quarter chord sits 0.196 m aft of the straight blade's.
  EXPECT_NEAR(recover(g, L.k_tip).x_qc - recover(g, 8).x_qc, 0.19579, 0.01);
  // A plane inside the sc1095 -> sc1094r8 blend: thickness/chord between the
  // two and at the blend's weight.
  const Block& b = g.blocks[0];
  const auto& wall = patch(g, "wall", Face::JMin);
  auto thickness = [&](int k) {
    double t = 0;
    for (int i = wall.begin[0]; i <= wall.end[0]; ++i) {
      const Pt a = node(b, i, 0, k), c = node(b, b.ni - 1 - i, 0, k);
      t = std::max(t, std::hypot(a.x - c.x, a.y - c.y));
    }
    return t / p.chord.at(L.radius[k]);
  };
  // Direct section check at the blend midpoint instead of hunting a k plane.
  const AirfoilCoordinates mid = p.section(0.5 * (3.84366 + 4.089));
  const AirfoilCoordinates sa = p.airfoils.at("sc1095"), sb = p.airfoils.at("sc1094r8");
  auto tc = [](const AirfoilCoordinates& s) {
    double t = 0;
    for (std::size_t k = 0; k < s.size(); ++k) t = std::max(t, s.y[s.size() - 1 - k] - s.y[k]);
    return t;
  };
  EXPECT_NEAR(tc(mid), 0.5 * (tc(sa) + tc(sb)), 2e-4);
  for (int k = L.k_root; k <= L.k_tip; ++k) {
    const SectionBlend bl = p.blend_at(L.radius[k]);
    const double want = bl.weight == 0 ? tc(p.airfoils.at(bl.a))
                                       : (1 - bl.weight) * tc(p.airfoils.at(bl.a)) + bl.weight * tc(p.airfoils.at(bl.b));
    EXPECT_NEAR(thickness(k), want, 2e-3) << "k " << k << " r " << L.radius[k];
  }
}

TEST(BladeMesh, QualityReportAndWriters) {
  const BladePlanform p = caradonna_tung_planform(0.2);
  BladeMeshOptions o = coarse();
  const Grid g = make_blade_ch_mesh(p, o);
  const BladeMeshQuality q = blade_mesh_quality(g);
  std::printf("%s\n", q.summary().c_str());
  EXPECT_GT(q.grid.min_volume, 0);
  EXPECT_EQ(q.grid.non_positive_count, 0u);
  EXPECT_LT(q.grid.max_skew_deg, 90);
  // Exact first layer of make_c_mesh: wall_spacing reference chords on the blade.
  EXPECT_NEAR(q.wall_spacing_min, o.wall_spacing * 0.1905, 0.05 * o.wall_spacing * 0.1905);
  EXPECT_NEAR(q.wall_spacing_max, o.wall_spacing * 0.1905, 0.25 * o.wall_spacing * 0.1905);
  EXPECT_NE(q.summary().find("wall spacing"), std::string::npos);
  const fs::path dir = fs::temp_directory_path() / "rf_blade_mesh_out";
  fs::remove_all(dir);
  const fs::path vts = write_blade_mesh(dir, g);
  EXPECT_TRUE(fs::exists(vts));
  EXPECT_TRUE(fs::exists(dir / "grid.xyz"));
  const Grid back = read_plot3d_grid(dir / "grid.xyz");
  ASSERT_EQ(back.blocks.size(), 1u);
  EXPECT_EQ(back.blocks[0].nk, g.blocks[0].nk);
  EXPECT_EQ(back.blocks[0].x, g.blocks[0].x);
}

TEST(BladeMesh, NonPositiveVolumeIsRefusedNamingBlockAndCell) {
  Grid g = make_blade_ch_mesh(caradonna_tung_planform(0.2), coarse());
  Block& b = g.blocks[0];
  // Push node (30, 1, 5) through the wall.
  const auto n = b.node(30, 1, 5), w = b.node(30, 0, 5);
  b.y[n] = b.y[w] - 3 * (b.y[n] - b.y[w]);
  try {
    check_cell_volumes(g);
    ADD_FAILURE() << "no GridError";
  } catch (const GridError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("non-positive cell volume"), std::string::npos) << m;
    EXPECT_NE(m.find("block 0 (i, j, k) = (3"), std::string::npos) << m;
  }
}

TEST(BladeMesh, HubExtensionAndInviscidRootPlane) {
  const BladePlanform p = caradonna_tung_planform(0.3);
  BladeMeshOptions o = coarse();
  o.hub_span = 5;
  o.hub_radius = 0.05;
  o.root_bc = BcType::InviscidWall;
  const Grid g = make_blade_ch_mesh(p, o);
  const BladeSpanLayout L = blade_span_layout(p, o);
  EXPECT_EQ(g.blocks[0].nk, 17 + 6 + 5);
  EXPECT_EQ(L.k_root, 5);
  EXPECT_EQ(L.k_wall_begin, 5 - o.tip_cap_sections);
  EXPECT_DOUBLE_EQ(L.z.front(), 0.05);
  EXPECT_EQ(patch(g, "root", Face::KMin).type, BcType::InviscidWall);
  EXPECT_EQ(patch(g, "root_cut", Face::JMin).end[1], L.k_wall_begin);
  EXPECT_NO_THROW(check_boundary_coverage(g));
}

TEST(BladeMesh, RefusesBadOptions) {
  const BladePlanform p = caradonna_tung_planform(0.2);
  auto msg = [&](BladeMeshOptions o) -> std::string {
    try {
      make_blade_ch_mesh(p, o);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  BladeMeshOptions o = coarse();
  o.wrap = 64;
  EXPECT_NE(msg(o).find("mesh.wrap: 64 must be odd"), std::string::npos);
  o = coarse();
  o.tip_span = 2;
  EXPECT_NE(msg(o).find("mesh.tip_span"), std::string::npos);
  o = coarse();
  o.hub_span = 5;
  o.hub_radius = 0.19;
  EXPECT_NE(msg(o).find("mesh.hub_radius"), std::string::npos);
}

TEST(BladeMesh, CaseFileBlocks) {
  auto apply = [](const BlockSpec& spec, const std::string& variant, const std::string& info) {
    ParamSchema s = spec.schema;
    s.merge(spec.variants.at(variant));
    return params_from_info(s, info);
  };
  const Params mesh = apply(blade_mesh_block_spec(), "blade_ch",
                            "type blade_ch; wrap 65; normal 17; span 17; tip_span 6; farfield_chords 8; "
                            "wall_spacing 5e-3; root inviscid_wall; wall viscous");
  const BladeMeshOptions o = blade_mesh_options_from_params(mesh);
  EXPECT_EQ(o.wrap, 65);
  EXPECT_EQ(o.span, 17);
  EXPECT_EQ(o.tip_span, 6);
  EXPECT_DOUBLE_EQ(o.farfield_chords, 8);
  EXPECT_DOUBLE_EQ(o.wall_spacing, 5e-3);
  EXPECT_EQ(o.root_bc, BcType::InviscidWall);
  EXPECT_EQ(o.wall_bc, BcType::ViscousWall);
  EXPECT_THROW(apply(blade_mesh_block_spec(), "blade_ch", "type blade_ch; spann 3"), ConfigError);
  EXPECT_EQ(o.topology, BladeTopology::CH);
  const BladeMeshOptions co = blade_mesh_options_from_params(
      apply(blade_mesh_block_spec(), "blade_co", "type blade_co; wrap 65; tip_span 9; co_stretching 1.2"));
  EXPECT_EQ(co.topology, BladeTopology::CO);
  EXPECT_EQ(co.tip_span, 9);
  EXPECT_DOUBLE_EQ(co.co_stretching, 1.2);
  EXPECT_THROW(apply(blade_mesh_block_spec(), "blade_ch", "type blade_ch; co_stretching 1.2"), ConfigError);
  const PathResolver resolve = [](const std::string& s) { return kData / s; };
  const Params uh = apply(blade_block_spec(), "uh60a", "planform uh60a; tables uh60a");
  const BladePlanform p = planform_from_params(uh, resolve);
  EXPECT_EQ(p.name, "uh60a");
  EXPECT_DOUBLE_EQ(p.radius, 8.178);
  EXPECT_EQ(p.airfoils.size(), 2u);
  const Params ct = apply(blade_block_spec(), "caradonna_tung", "planform caradonna_tung; root_cutout 0.2");
  EXPECT_DOUBLE_EQ(planform_from_params(ct, resolve).root_cutout, 0.2);
  EXPECT_THROW(apply(blade_block_spec(), "caradonna_tung", "planform caradonna_tung"), ConfigError);  // required
  const Params rect =
      apply(blade_block_spec(), "rectangular", "planform rectangular; radius 2; chord 0.2; root_cutout 0.4");
  EXPECT_DOUBLE_EQ(planform_from_params(rect, resolve).chord.at(1.0), 0.2);
}


// The thesis's coarse size (133 x 43 x 43, Section 3) on the UH-60A, C-H and C-O.
TEST(BladeMesh, Uh60aThesisCoarseSize133x43x43) {
  const BladePlanform p = read_planform_tables(kData / "uh60a", kData / "airfoils");
  BladeMeshOptions o;  // defaults: wrap 133, normal 43, span 31, tip_span 12
  o.farfield_chords = 10;
  o.wall_spacing = 1e-3;
  for (BladeTopology t : {BladeTopology::CH, BladeTopology::CO}) {
    o.topology = t;
    const auto t0 = std::chrono::steady_clock::now();
    const Grid g = make_blade_mesh(p, o);
    const double t_make = seconds_since(t0);
    const BladeMeshQuality q = blade_mesh_quality(g);
    std::printf("UH-60A %s %dx%dx%d (%zu cells): made and checked in %.2f s\n%s\n",
                t == BladeTopology::CH ? "C-H" : "C-O", g.blocks[0].ni, g.blocks[0].nj, g.blocks[0].nk,
                g.blocks[0].cell_count(), t_make, q.summary().c_str());
    EXPECT_EQ(g.blocks[0].ni, 133);
    EXPECT_EQ(g.blocks[0].nj, 43);
    EXPECT_EQ(g.blocks[0].nk, 43);
    EXPECT_GT(q.grid.min_volume, 0);
    EXPECT_NEAR(q.wall_spacing_max, 1e-3 * p.reference_chord(), 0.05e-3 * p.reference_chord());
    EXPECT_NEAR(q.wall_spacing_min, 1e-3 * p.reference_chord(), 0.05e-3 * p.reference_chord());
  }
}

TEST(BladeMesh, CoMeshFoldsTheTip) {
  for (const char* which : {"caradonna_tung", "uh60a"}) {
    const BladePlanform p = std::string(which) == "uh60a"
                                ? read_planform_tables(kData / "uh60a", kData / "airfoils")
                                : caradonna_tung_planform(0.2);
    BladeMeshOptions o = coarse();
    o.tip_span = 9;
    const auto t0 = std::chrono::steady_clock::now();
    Grid g;
    try {
      g = make_blade_co_mesh(p, o);
    } catch (const std::exception& e) {
      ADD_FAILURE() << which << ": " << e.what();
      continue;
    }
    const BladeMeshQuality q = blade_mesh_quality(g);
    std::printf("C-O %s %dx%dx%d: %.3f s\n%s\n", which, g.blocks[0].ni, g.blocks[0].nj, g.blocks[0].nk,
                seconds_since(t0), q.summary().c_str());
    const Block& b = g.blocks[0];
    EXPECT_EQ(b.nk, 17 + 9);
    // Folded plane: mirror pairs coincide; the wall closes outboard of R.
    for (int i = 0; i < b.ni; ++i) {
      const Pt a = node(b, i, 0, b.nk - 1), c = node(b, b.ni - 1 - i, 0, b.nk - 1);
      EXPECT_EQ(std::hypot(a.x - c.x, a.y - c.y, a.z - c.z), 0.0);
    }
    double zmax = 0;
    for (int i = 0; i < b.ni; ++i) zmax = std::max(zmax, node(b, i, 0, b.nk - 1).z);
    EXPECT_GT(zmax, p.radius);
    EXPECT_LT(zmax, p.radius + 0.1 * p.chord.at(p.radius));  // about half the tip thickness
    EXPECT_EQ(patch(g, "tip_fold", Face::KMax).type, BcType::Connection);
    EXPECT_NO_THROW(check_boundary_coverage(g));
    EXPECT_TRUE(fs::exists(write_blade_mesh(fs::temp_directory_path() / (std::string("rf_blade_co_mesh_") + which), g)));
  }
}

// The thesis's fine sizes (217 x 71 x 61, C-H and C-O) on the UH-60A: valid.
// About 1.5 s alone, 4 s on a loaded machine: disabled by default (run with
// --gtest_also_run_disabled_tests --gtest_filter='*217x71x61').
TEST(BladeMesh, DISABLED_Uh60aThesisFineSizes217x71x61) {
  const BladePlanform p = read_planform_tables(kData / "uh60a", kData / "airfoils");
  BladeMeshOptions o;
  o.wrap = 217;
  o.normal = 71;
  o.span = 43;
  o.tip_span = 18;
  o.farfield_chords = 10;
  o.wall_spacing = 1e-3;
  for (BladeTopology t : {BladeTopology::CH, BladeTopology::CO}) {
    o.topology = t;
    const auto t0 = std::chrono::steady_clock::now();
    const Grid g = make_blade_mesh(p, o);
    const double s = seconds_since(t0);
    const BladeMeshQuality q = blade_mesh_quality(g);
    std::printf("UH-60A %s %dx%dx%d: made and checked in %.2f s\n%s\n", t == BladeTopology::CH ? "C-H" : "C-O",
                g.blocks[0].ni, g.blocks[0].nj, g.blocks[0].nk, s, q.summary().c_str());
    EXPECT_EQ(g.blocks[0].nk, 61);
    EXPECT_GT(q.grid.min_volume, 0);
  }
}
