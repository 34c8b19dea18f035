// Case files: INFO and JSON, --set overrides, core blocks with variants, model
// blocks validated by the selected plugin's schema, all problems reported at once.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "rotorflow/core/case_kind.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/strings.hpp"
#include "rotorflow/sdk/turbulence_model.hpp"

namespace fs = std::filesystem;
using namespace rotorflow;

namespace {

class LocalModel final : public TurbulenceModel {
 public:
  static ParamSchema valid_params() {
    ParamSchema s;
    s.add_real("cw2", 0.3).range(0.0, 1.0);
    return s;
  }
  explicit LocalModel(const Params& p) : cw2(p.real("cw2")) {}
  int transport_equations() const override { return 1; }
  void eddy_viscosity(const TurbulenceBlock&, double*) override {}
  double advance(const TurbulenceBlock&, const double*) override { return 0.0; }
  double cw2;
};

struct Fixture : ::testing::Test {
  Registry registry;
  CaseKindTable table;
  // One folder per process: ctest runs the fixture's tests in parallel.
  fs::path dir = fs::temp_directory_path() / ("rotorflow_case_tests_" + std::to_string(::getpid()));

  void SetUp() override {
    registry.add<TurbulenceModel, LocalModel>("spalart_allmaras", "1.0", "test");
    CaseKind k;
    k.name = "airfoil";
    BlockSpec flow;
    flow.name = "flow";
    flow.required = true;
    flow.schema.add_real("mach").make_required().range(0.0, 5.0, false, true);
    flow.schema.add_real("alpha_deg", 0.0).range(-180, 180);
    BlockSpec mesh;
    mesh.name = "mesh";
    mesh.discriminator = "type";
    mesh.schema.add_choice("type", {"c_mesh", "plot3d"}, std::string("c_mesh"));
    mesh.variants["c_mesh"].add_int("wrap", 129).at_least(9);
    mesh.variants["plot3d"].add_string("file").make_required();
    BlockSpec turb;
    turb.name = "turbulence";
    turb.plugin_kind = "turbulence";
    turb.default_plugin = "spalart_allmaras";
    k.blocks = {flow, mesh, turb};
    k.run = [](RunContext&) { return RunStatus::Converged; };
    table.add(k);
    fs::create_directories(dir);
  }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path f = dir / name;
    std::ofstream(f) << text;
    return f.string();
  }
  std::string problems(const std::string& file, const std::vector<std::string>& sets = {}) {
    try {
      load_case(file, sets, table, registry);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
};

}  // namespace

TEST_F(Fixture, ValidCaseWithVariantAndPluginDefaults) {
  const auto f = write("good.info", "; comment\ncase { name c1 }\nflow { mach 0.8; alpha_deg 1.25 }\n"
                                    "mesh { type plot3d; file grid.xyz }\nturbulence { cw2 0.5 }\n");
  const Case c = load_case(f, {}, table, registry);
  EXPECT_EQ(c.name, "c1");
  EXPECT_EQ(c.kind, "airfoil");
  EXPECT_DOUBLE_EQ(c.params("flow").real("mach"), 0.8);
  EXPECT_EQ(c.params("mesh").text("file"), "grid.xyz");
  EXPECT_EQ(c.block("turbulence").plugin, "spalart_allmaras");
  auto model = c.create<TurbulenceModel>(registry, "turbulence");
  EXPECT_DOUBLE_EQ(dynamic_cast<LocalModel&>(*model).cw2, 0.5);
}

TEST_F(Fixture, JsonCaseReadsTheSame) {
  const auto f = write("good.json", R"({"case": {"name": "j"}, "flow": {"mach": 0.5}, "mesh": {"wrap": 65}})");
  const Case c = load_case(f, {}, table, registry);
  EXPECT_DOUBLE_EQ(c.params("flow").real("mach"), 0.5);
  EXPECT_EQ(c.params("mesh").integer("wrap"), 65);
}

TEST_F(Fixture, SetOverridesAreValidatedLikeTheFile) {
  const auto f = write("set.info", "flow { mach 0.8 }\n");
  const Case c = load_case(f, {"flow.mach=0.3", "mesh.wrap=33"}, table, registry);
  EXPECT_DOUBLE_EQ(c.params("flow").real("mach"), 0.3);
  EXPECT_EQ(c.params("mesh").integer("wrap"), 33);
  const std::string msg = problems(f, {"flow.mach=fast", "flow.machh=1"});
  EXPECT_NE(msg.find("flow.mach: 'fast' is not a valid real"), std::string::npos) << msg;
  EXPECT_NE(msg.find("flow.machh: unknown parameter 'machh'. Did you mean 'mach'?"), std::string::npos) << msg;
}

TEST_F(Fixture, AllProblemsOfAFileInOneReport) {
  const auto f = write("bad.info", "flow { mach 7; alpha_deg high }\nmesh { type c_mesh; wrapp 12 }\n"
                                   "turbulence { plugin spalart_allmara }\nsolvr { cfl 3 }\n");
  const std::string msg = problems(f);
  const std::vector<std::string> expected = {
      f + ": flow.mach: parameter 'mach' = 7 violates 0 < mach <= 5",
      f + ": flow.alpha_deg: 'high' is not a valid real",
      f + ": mesh.wrapp: unknown parameter 'wrapp'. Did you mean 'wrap'?",
      f + ": turbulence.plugin: unknown turbulence plugin 'spalart_allmara'. Did you mean 'spalart_allmaras'?",
      f + ": solvr: unknown block 'solvr' for case kind 'airfoil'."};
  for (const auto& e : expected) EXPECT_NE(msg.find(e), std::string::npos) << e << "\n--- got:\n" << msg;
}

TEST_F(Fixture, PluginSchemaErrorsCarryThePluginName) {
  const auto f = write("plugin.info", "flow { mach 0.5 }\nturbulence { plugin spalart_allmaras; cw2 2; cw3 1 }\n");
  const std::string msg = problems(f);
  EXPECT_NE(msg.find(f + ": turbulence.cw2 (spalart_allmaras): parameter 'cw2' = 2 violates 0 <= cw2 <= 1"),
            std::string::npos) << msg;
  EXPECT_NE(msg.find(f + ": turbulence.cw3 (spalart_allmaras): unknown parameter 'cw3'. Did you mean 'cw2'?"),
            std::string::npos) << msg;
}

TEST_F(Fixture, MissingBlocksKindsAndVariants) {
  const std::string no_flow = problems(write("noflow.info", "mesh { type plot3d }\n"));
  EXPECT_NE(no_flow.find("missing required block 'flow'"), std::string::npos) << no_flow;
  EXPECT_NE(no_flow.find("mesh.file: missing required parameter 'file'"), std::string::npos) << no_flow;
  const std::string bad_variant = problems(write("variant.info", "flow { mach 0.5 }\nmesh { type o_mesh }\n"));
  EXPECT_NE(bad_variant.find("mesh.type: 'o_mesh' is not allowed; expected one of c_mesh, plot3d"),
            std::string::npos) << bad_variant;
  const std::string bad_kind = problems(write("kind.info", "case { kind airfol }\n"));
  EXPECT_NE(bad_kind.find("unknown case kind 'airfol'. Did you mean 'airfoil'?"), std::string::npos) << bad_kind;
}

TEST_F(Fixture, UnreadableFilesAreConfigErrors) {
  EXPECT_NE(problems((dir / "nope.info").string()).find("cannot open the case file"), std::string::npos);
  EXPECT_NE(problems(write("broken.json", "{\"flow\": ")).find("cannot parse JSON"), std::string::npos);
}

TEST_F(Fixture, DeclaredDiscriminatorValueWithoutVariantTakesCommonKeysOnly) {
  CaseKind k;
  k.name = "moving";
  BlockSpec motion;
  motion.name = "motion";
  motion.discriminator = "type";
  motion.schema.add_choice("type", {"none", "pitch"}, std::string("none"));
  motion.variants["pitch"].add_real("amplitude_deg", 0.0);
  k.blocks = {motion};
  k.run = [](RunContext&) { return RunStatus::Converged; };
  table.add(k);
  EXPECT_NO_THROW(load_case(write("m0.info", "case { kind moving }\n"), {}, table, registry));
  EXPECT_NO_THROW(load_case(write("m1.info", "case { kind moving }\nmotion { type none }\n"), {}, table, registry));
  const std::string msg = problems(write("m2.info", "case { kind moving }\nmotion { type none; amplitude_deg 2 }\n"));
  EXPECT_NE(msg.find("motion.amplitude_deg: unknown parameter 'amplitude_deg'"), std::string::npos) << msg;
}

TEST_F(Fixture, CaseKindValidateRunsAfterTheSchemasPass) {
  // CaseKind::validate: cross-key checks that no schema expresses (here a
  // sorted list), run by load_case — so `rotorflow check` reports them — and
  // only once every block passed its schema.
  CaseKind k;
  k.name = "sweep";
  BlockSpec table_block;
  table_block.name = "table";
  table_block.schema.add_real_list("machs");
  k.blocks = {table_block};
  k.run = [](RunContext&) { return RunStatus::Converged; };
  int calls = 0;
  k.validate = [&calls](const Case& c) {
    ++calls;
    const auto m = c.params("table").reals("machs");
    for (std::size_t i = 1; i < m.size(); ++i)
      if (!(m[i] > m[i - 1])) throw ConfigError(c.file + ": table.machs: expected strictly increasing values");
  };
  table.add(k);
  EXPECT_NO_THROW(load_case(write("s0.info", "case { kind sweep }\ntable { machs 0.3,0.5 }\n"), {}, table, registry));
  EXPECT_EQ(calls, 1);
  EXPECT_NE(problems(write("s1.info", "case { kind sweep }\ntable { machs 0.5,0.3 }\n"))
                .find("table.machs: expected strictly increasing values"),
            std::string::npos);
  EXPECT_EQ(calls, 2);
  // A schema error stops before validate runs.
  EXPECT_NE(problems(write("s2.info", "case { kind sweep }\ntable { machs 0.5,x }\n")), "");
  EXPECT_EQ(calls, 2);
}

// ---- Issue 18: classes 1, 4, 6 and 10 in the case-file reader ----

TEST_F(Fixture, DeepNestingIsRefusedBeforeParsing) {
  std::string deep = "flow { mach 0.5 }\nx {";
  for (int i = 0; i < 1000; ++i) deep += " a {";
  for (int i = 0; i < 1000; ++i) deep += " }";
  deep += " }\n";
  EXPECT_NE(problems(write("deep.info", deep)).find("deep.info:2: blocks nested deeper than 64 levels"),
            std::string::npos);
  std::string json = "{\"flow\": {\"mach\": 0.5, \"x\": ";
  for (int i = 0; i < 1000; ++i) json += "[";
  for (int i = 0; i < 1000; ++i) json += "]";
  json += "}}";
  EXPECT_NE(problems(write("deep.json", json)).find("blocks nested deeper than 64 levels"), std::string::npos);
  // Braces in comments and quoted strings do not count.
  EXPECT_EQ(problems(write("braces.info", "; {{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{{\n"
                                          "flow { mach 0.5 }\n")),
            "");
}

TEST_F(Fixture, NulBytesAndByteOrderMarks) {
  EXPECT_NE(problems(write("nul.info", std::string("flow { mach 0.5 }\nmesh { wrap 1") + '\0' + "29 }\n"))
                .find("nul.info:2: NUL byte in the case file"),
            std::string::npos);
  EXPECT_EQ(problems(write("bom.info", "\xEF\xBB\xBF" "flow { mach 0.5 }\n")), "");
  EXPECT_EQ(problems(write("bom.json", "\xEF\xBB\xBF{\"flow\": {\"mach\": 0.5}}")), "");
}

TEST_F(Fixture, SetPathsWithEmptyKeysAreRefused) {
  const std::string f = write("ok.info", "flow { mach 0.5 }\n");
  for (const char* s : {"flow.=5", ".mach=5", "flow..mach=5"})
    EXPECT_NE(problems(f, {s}).find("got an empty key"), std::string::npos) << s;
}

TEST_F(Fixture, IncludesStayInsideTheCaseFolder) {
  fs::create_directories(dir / "parts");
  write("parts/flow.inc", "flow { mach 0.5 }\n");
  EXPECT_EQ(problems(write("inc.info", "#include \"parts/flow.inc\"\nmesh { wrap 129 }\n")), "");
  const std::string outside = problems(write("outside.info", "#include \"/etc/passwd\"\nflow { mach 0.5 }\n"));
  EXPECT_NE(outside.find("outside.info:1: #include \"/etc/passwd\" is outside the case file's folder"),
            std::string::npos)
      << outside;
  EXPECT_EQ(outside.find("root:"), std::string::npos) << outside;
  EXPECT_NE(problems(write("up.info", "#include \"../x.info\"\nflow { mach 0.5 }\n")).find("is outside"),
            std::string::npos);
  // A recursive include ends with a clear error, not a stack overflow.
  write("self.info", "#include \"self.info\"\n");
  EXPECT_NE(problems((dir / "self.info").string()).find("includes nested deeper than 16 levels"), std::string::npos);
}

TEST_F(Fixture, NonRegularCaseFilesAreRefused) {
  EXPECT_NE(problems(dir.string()).find("a directory, not a regular file"), std::string::npos);
  EXPECT_NE(problems("/dev/zero").find("a character device, not a regular file"), std::string::npos);
}
