// Case files (INFO or JSON, chosen by the first byte) through load_case with a
// kind that has every kind of block: core blocks with a discriminator and
// variants, every parameter type, a model block validated by a plugin schema.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "rotorflow/core/case_kind.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/turbulence_model.hpp"

using namespace rotorflow;

namespace {

class Model final : public TurbulenceModel {
 public:
  static ParamSchema valid_params() {
    ParamSchema s;
    s.add_real("cw2", 0.3).range(0.0, 1.0);
    s.add_int("sweeps", 2).range(1, 8);
    return s;
  }
  explicit Model(const Params&) {}
  int transport_equations() const override { return 1; }
  void eddy_viscosity(const TurbulenceBlock&, double*) override {}
  double advance(const TurbulenceBlock&, const double*) override { return 0.0; }
};

struct World {
  Registry registry;
  CaseKindTable table;
  World() {
    registry.add<TurbulenceModel, Model>("spalart_allmaras", "1.0", "fuzz");
    CaseKind k;
    k.name = "airfoil";
    BlockSpec flow;
    flow.name = "flow";
    flow.required = true;
    flow.schema.add_real("mach").make_required().range(0.0, 5.0, false, true);
    flow.schema.add_bool("viscous", false);
    flow.schema.add_real_list("stations");
    flow.schema.add_string("name", std::string("x"));
    flow.schema.add_choice("limiter", {"koren", "minmod"}, std::string("koren"));
    flow.schema.add_int("wrap", 129).at_least(9);
    flow.schema.add_int("seed", 1).range(0, 9e18);
    BlockSpec mesh;
    mesh.name = "mesh";
    mesh.discriminator = "type";
    mesh.schema.add_choice("type", {"c_mesh", "plot3d"}, std::string("c_mesh"));
    mesh.variants["c_mesh"].add_int("normal", 65).at_least(5);
    mesh.variants["plot3d"].add_string("file").make_required().with_unit("file");
    BlockSpec turb;
    turb.name = "turbulence";
    turb.plugin_kind = "turbulence";
    turb.default_plugin = "spalart_allmaras";
    k.blocks = {flow, mesh, turb};
    k.run = [](RunContext&) { return RunStatus::Converged; };
    table.add(k);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static World world;
  const bool json = size > 0 && data[0] == '{';
  const auto file = fuzz::input_file(data, size, json ? ".json" : ".info");
  try {
    (void)load_case(file.string(), {}, world.table, world.registry);
  } catch (const Error&) {
    // Bad input, reported: what the reader must do.
  }
  return 0;
}
