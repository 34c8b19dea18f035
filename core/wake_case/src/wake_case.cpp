// Case kind `wake`: blocks of issue 6 and the run function.
#include <chrono>

#include <boost/property_tree/ptree.hpp>
#include <fmt/format.h>

#include "rotorflow/core/output.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/wake/velocity_error.hpp"
#include "rotorflow/sdk/wake_inducer.hpp"
#include "rotorflow/wake_case/wake_case.hpp"

namespace rotorflow {
namespace {

using Clock = std::chrono::steady_clock;

BlockSpec geometry_block() {
  BlockSpec b;
  b.name = "geometry";
  b.doc = "vortex segments: vortex_ring, helix, random or file";
  b.required = true;
  b.discriminator = "type";
  b.schema.add_choice("type", {"vortex_ring", "helix", "random", "file"})
      .make_required()
      .with_doc("geometry of the vortex segments");
  b.schema.add_real("circulation", 1.0).with_unit("L^2/T").with_doc("circulation of every segment (random: the maximum |Gamma|)");

  ParamSchema ring;
  ring.add_real("radius", 1.0).at_least(0.0, false).with_unit("L").with_doc("ring radius, ring in z = 0 about the z axis");
  ring.add_int("segments", 64).at_least(3).with_unit("-").with_doc("sides of the inscribed polygon");
  b.variants["vortex_ring"] = ring;

  ParamSchema helix;
  helix.add_int("blades", 4).at_least(1).with_unit("-").with_doc("number of tip vortices (blades)");
  helix.add_real("turns", 2.0).at_least(0.0, false).with_unit("-").with_doc("turns of each helix");
  helix.add_real("radius", 1.0).at_least(0.0, false).with_unit("L").with_doc("helix radius (rotor radius)");
  helix.add_real("pitch", 0.2).with_unit("L").with_doc("descent along -z per turn");
  helix.add_int("segments_per_turn", 36).at_least(3).with_unit("-").with_doc("straight segments per turn");
  b.variants["helix"] = helix;

  ParamSchema random;
  random.add_int("count", 1000).at_least(1).with_unit("-").with_doc("number of segments");
  random.add_int("seed", 1).at_least(0).with_unit("-").with_doc("random seed");
  random.add_real("half_width", 1.0).at_least(0.0, false).with_unit("L").with_doc("midpoints uniform in [-h, h]^3");
  random.add_real("length", 0.05).at_least(0.0, false).with_unit("L").with_doc("mean segment length (uniform in [0.5, 1.5] x)");
  b.variants["random"] = random;

  ParamSchema file;
  file.add_string("path").make_required().with_unit("file").with_doc("CSV x0,y0,z0,x1,y1,z1,gamma[,core_radius], relative to the case file");
  b.variants["file"] = file;
  return b;
}

BlockSpec core_block() {
  BlockSpec b;
  b.name = "core";
  b.doc = "vortex core model (thesis Eq. 2.26)";
  b.schema.add_choice("model", {"none", "vatistas1", "vatistas2", "lamb_oseen", "rankine"}, std::string("vatistas1"))
      .with_doc("core model: Scully/Vatistas n=1 (Eq. 2.26), Vatistas n=2, Lamb-Oseen, Rankine");
  b.schema.add_real("radius", 0.05).at_least(0.0).with_unit("L").with_doc("core radius of every segment");
  return b;
}

BlockSpec targets_block() {
  BlockSpec b;
  b.name = "targets";
  b.doc = "evaluation points: random_box or axis";
  b.required = true;
  b.discriminator = "type";
  b.schema.add_choice("type", {"random_box", "axis"}).make_required().with_doc("target distribution");
  b.schema.add_int("count", 1000).at_least(1).with_unit("-").with_doc("number of targets");
  ParamSchema box;
  box.add_int("seed", 2).at_least(0).with_unit("-").with_doc("random seed");
  box.add_real("half_width", 1.0).at_least(0.0, false).with_unit("L").with_doc("half width in x and y (and z unless half_height)");
  box.add_real("half_height").at_least(0.0, false).with_unit("L").with_doc("half width in z (a blade-like slab); default half_width");
  box.add_real_list("center", std::vector<double>{0.0, 0.0, 0.0}).with_unit("L").with_doc("box centre x y z");
  b.variants["random_box"] = box;
  ParamSchema axis;
  axis.add_real("extent", 1.0).at_least(0.0).with_unit("L").with_doc("points on the z axis in [-extent, extent]");
  b.variants["axis"] = axis;
  return b;
}

BlockSpec wake_block() {
  BlockSpec b;
  b.name = "wake";
  b.doc = "the WakeInducer evaluating the velocities";
  b.plugin_kind = WakeInducer::kKind;
  b.default_plugin = "direct";
  return b;
}

BlockSpec compare_block() {
  BlockSpec b;
  b.name = "compare";
  b.doc = "compare with a reference WakeInducer (omit to time the plugin alone)";
  b.schema.add_string("reference", std::string("direct")).with_doc("reference plugin, run with its default parameters");
  b.schema.add_bool("gradient", false).with_doc("also compare velocity gradients (max_gradient_rel_error)");
  return b;
}

struct Evaluation {
  wake::VelocityArrays velocity;
  double seconds = 0.0;
};

Evaluation evaluate(WakeInducer& inducer, const wake::SegmentArrays& s, const wake::PointArrays& p,
                    bool gradient) {
  Evaluation e{wake::VelocityArrays(p.size(), gradient)};
  InducedVelocity out = e.velocity.view();
  const auto t0 = Clock::now();
  inducer.induce(s.view(), p.view(), out);
  e.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!std::isfinite(e.velocity.u[i]) || !std::isfinite(e.velocity.v[i]) || !std::isfinite(e.velocity.w[i]))
      throw NumericalError(fmt::format("wake: non-finite velocity at target {} ({}, {}, {})", i, p.x[i], p.y[i], p.z[i]));
  return e;
}

RunStatus run_wake(RunContext& ctx) {
  const Case& c = ctx.c;
  const wake::SegmentArrays segments = wake::segments_from_case(c);
  const wake::PointArrays targets = wake::targets_from_case(c);
  const bool compare = c.has("compare");
  const bool gradient = compare && c.params("compare").flag("gradient");
  ctx.progress.message(fmt::format("wake: {} segments ({} core), {} targets, plugin {}", segments.size(),
                                   to_string(segments.core), targets.size(), c.block("wake").plugin));

  auto inducer = c.create<WakeInducer>(ctx.registry, "wake");
  const Evaluation result = evaluate(*inducer, segments, targets, gradient);

  {
    CsvWriter csv(ctx.out_dir / "velocities.csv", {"x", "y", "z", "u", "v", "w"});
    for (std::size_t i = 0; i < targets.size(); ++i)
      csv.row({targets.x[i], targets.y[i], targets.z[i], result.velocity.u[i], result.velocity.v[i],
               result.velocity.w[i]});
  }
  ctx.summary["segments"] = segments.size();
  ctx.summary["targets"] = targets.size();
  ctx.summary["seconds"] = result.seconds;
  ctx.summary["interactions_per_second"] =
      result.seconds > 0 ? double(segments.size()) * double(targets.size()) / result.seconds : 0.0;

  if (compare) {
    const std::string ref_name = c.params("compare").text("reference");
    const RegistryEntry& entry = ctx.registry.get(WakeInducer::kKind, ref_name);
    Diagnostics diag;
    const Params ref_params = entry.schema.apply(boost::property_tree::ptree(), c.file, "compare", ref_name, diag);
    diag.throw_if_any();
    auto reference = ctx.registry.create<WakeInducer>(ref_name, ref_params);
    const Evaluation ref = evaluate(*reference, segments, targets, gradient);
    const wake::ErrorNorms e = wake::error_norms(result.velocity, ref.velocity);
    ctx.summary["reference"] = ref_name;
    ctx.summary["reference_seconds"] = ref.seconds;
    ctx.summary["speedup"] = result.seconds > 0 ? ref.seconds / result.seconds : 0.0;
    ctx.summary["max_abs_error"] = e.max_abs;
    ctx.summary["max_rel_error"] = e.max_rel;
    ctx.summary["rms_error"] = e.rms;
    ctx.summary["max_reference_speed"] = e.max_reference_speed;
    if (gradient) ctx.summary["max_gradient_rel_error"] = wake::gradient_error(result.velocity, ref.velocity);
  }
  return RunStatus::Converged;
}

// Segments and targets held as structures of arrays (endpoints, circulation,
// core; positions, velocities, gradients, a reference copy) plus the
// inducers' trees: bytes per item, rounded up.
constexpr double kBytesPerSegment = 256.0;
constexpr double kBytesPerTarget = 512.0;

std::vector<MemoryItem> wake_memory_estimate(const Case& c) {
  std::vector<MemoryItem> items;
  const Params& g = c.params("geometry");
  const std::string type = g.has("type") ? g.text("type") : "";
  double segments = 0;
  std::string keys;
  if (type == "vortex_ring" && g.has("segments")) {
    segments = static_cast<double>(g.integer("segments"));
    keys = "geometry.segments";
  } else if (type == "helix" && g.has("blades") && g.has("segments_per_turn") && g.has("turns")) {
    segments = static_cast<double>(g.integer("blades")) * g.real("turns") *
               static_cast<double>(g.integer("segments_per_turn"));
    keys = "geometry.blades x geometry.turns x geometry.segments_per_turn";
  } else if (type == "random" && g.has("count")) {
    segments = static_cast<double>(g.integer("count"));
    keys = "geometry.count";
  }
  if (segments > 0) items.push_back({segments * kBytesPerSegment, fmt::format("{} = {:.0f} segments", keys, segments)});
  if (c.has("targets") && c.params("targets").has("count")) {
    const double n = static_cast<double>(c.params("targets").integer("count"));
    items.push_back({n * kBytesPerTarget, fmt::format("targets.count = {:.0f}", n)});
  }
  return items;
}

}  // namespace

CaseKind make_wake_case_kind() {
  CaseKind k;
  k.name = "wake";
  k.doc = "velocity induced by vortex segments at targets through a WakeInducer, timed and compared (thesis 2.2.6, App. A)";
  k.blocks = {geometry_block(), core_block(), targets_block(), wake_block(), compare_block()};
  k.run = run_wake;
  k.estimate_memory = wake_memory_estimate;
  return k;
}

void register_wake_case_kinds(CaseKindTable& table) { table.add(make_wake_case_kind()); }

}  // namespace rotorflow
