// The indicial_fit case kind end to end: a loads.csv-like file with raw
// coefficients for a 2 deg step, divided by the step, fitted by Eq. 4.1; outputs
// coefficients.csv (Tables 4.1-4.6 shape), fit.csv and the summary keys.
#include <unistd.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rotorflow/core/case_kind.hpp"
#include "rotorflow/indicial/indicial_fit_case.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace fs = std::filesystem;
using namespace rotorflow;

namespace {

struct CaseFixture : ::testing::Test {
  // One folder per process: ctest runs the fixture's tests in parallel.
  fs::path dir = fs::temp_directory_path() / ("rotorflow_indicial_case_" + std::to_string(::getpid()));
  CaseKindTable table;
  Registry registry;
  void SetUp() override {
    fs::remove_all(dir);
    fs::create_directories(dir);
    register_indicial_case_kinds(table);
  }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
  RunStatus run(const fs::path& file, nlohmann::json& summary, const std::vector<std::string>& sets = {}) {
    const Case c = load_case(file.string(), sets, table, registry);
    Progress progress(true, false);
    RunContext ctx{c, registry, dir / "out", 1, std::nullopt, progress, summary};
    return table.get(c.kind).run(ctx);
  }
};

// Raw Cn for a 2 deg step at M = 0.5 from a two-term Eq. 4.1 series (exact D.1
// initial value and slope), with rows before the step (s < 0) that must be ignored.
std::string loads_csv() {
  const double m = 0.5, y = 2 * M_PI / std::sqrt(1 - m * m), step = 2.0 * M_PI / 180.0;
  const double a1 = 0.4, a2 = 0.6, b1 = 0.1, b2 = 0.5;
  const double t = (4 / m) / (y * (a1 * b1 + a2 * b2) + 4 / m * (1 - m) / (2 * m));
  std::ostringstream o;
  o.precision(17);
  o << "# lengths by the chord\ns,time,cl,cd,cm,cn,alpha_deg\n";
  for (int k = -5; k <= 1200; ++k) {
    const double s = 0.025 * k;
    const double cn = s < 0 ? 0.0 : (4 / m) * std::exp(-s / t) + y * (1 - a1 * std::exp(-b1 * s) - a2 * std::exp(-b2 * s));
    o << s << "," << s / m << ",0,0,0," << cn * step << ",0\n";
  }
  return o.str();
}

}  // namespace

TEST_F(CaseFixture, FitsALoadsFileAndWritesTableShapedCoefficients) {
  write("loads.csv", loads_csv());
  const fs::path c = write("fit.info", "case { name f; kind indicial_fit }\n"
                                       "input { file loads.csv; column cn; time_column s; step_deg 2 }\n"
                                       "model { terms 2; mach 0.5 }\noutput { }\n");
  nlohmann::json summary;
  EXPECT_EQ(run(c, summary), RunStatus::Converged);
  ASSERT_TRUE(summary.contains("coefficients"));
  EXPECT_LT(summary["max_error"].get<double>(), 1e-6);
  EXPECT_LT(summary["rms_error"].get<double>(), summary["max_error"].get<double>() + 1e-300);
  const auto& co = summary["coefficients"];
  EXPECT_NEAR(co["A"][0].get<double>(), 0.4, 1e-6);
  EXPECT_NEAR(co["b"][1].get<double>(), 0.5, 1e-6);
  EXPECT_NEAR(co["steady_value"].get<double>(), 2 * M_PI / std::sqrt(0.75), 1e-6);
  EXPECT_DOUBLE_EQ(co["initial_value"].get<double>(), 8.0);
  EXPECT_EQ(summary["samples"].get<int>(), 1201);  // s >= 0 only
  std::ifstream in(dir / "out" / "coefficients.csv");
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  // No comment line (DESIGN.md §5): what was fitted is in the summary.
  EXPECT_EQ(summary["fitted"].get<std::string>().rfind("Eq. 4.1", 0), 0u) << summary["fitted"];
  EXPECT_EQ(header, "A_1,b_1,A_2,b_2,T,nc_amplitude,steady_value");
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), 6);
  EXPECT_TRUE(fs::exists(dir / "out" / "fit.csv"));
}

TEST_F(CaseFixture, BadInputFileIsAnIoErrorNamingFileAndLine) {
  write("bad.csv", "s,cn\n0,1\n0.1,x1\n");
  const fs::path c = write("bad.info", "case { name b; kind indicial_fit }\ninput { file bad.csv }\n"
                                       "model { mach 0.5 }\n");
  nlohmann::json summary;
  try {
    run(c, summary);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3: column 'cn': 'x1' is not a finite number"), std::string::npos)
        << e.what();
  }
  const fs::path c2 = write("missing.info", "case { name m; kind indicial_fit }\ninput { file none.csv }\n"
                                            "model { mach 0.5 }\n");
  try {
    run(c2, summary);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("none.csv: cannot open"), std::string::npos) << e.what();
  }
}

TEST_F(CaseFixture, SchemaRejectsBadKeys) {
  write("loads.csv", loads_csv());
  const fs::path c = write("keys.info", "case { name k; kind indicial_fit }\ninput { file loads.csv }\n"
                                        "model { terms 20; form drag; mach 1.5 }\n");
  try {
    load_case(c.string(), {}, table, registry);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("model.terms"), std::string::npos) << msg;
    EXPECT_NE(msg.find("model.form"), std::string::npos) << msg;
    EXPECT_NE(msg.find("model.mach"), std::string::npos) << msg;
  }
}
