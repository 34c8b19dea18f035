// The `rotorflow` executable: exit codes (0 ok, 1 run failed, 2 bad input or
// usage), `plugins --json`, `describe`, and the corpus of bad case files in
// tests/bad_input (each FILE.info with FILE.expected: lines the error output must
// contain), every one of which must exit 2 without crashing.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Result {
  int exit_code = -1;
  std::string output;
};

Result run(const std::string& args) {
  const std::string cmd = std::string(ROTORFLOW_EXE) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  Result r;
  if (!pipe) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  // A crash (signal) is reported as exit code 128 + signal, never as 2.
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

}  // namespace

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("").exit_code, 2);
  const Result r = run("rnu cases/demo.info");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown command 'rnu'. Did you mean 'run'?"), std::string::npos) << r.output;
  EXPECT_EQ(run("run").exit_code, 2);
  EXPECT_EQ(run("run --bogus-option x.info").exit_code, 2);
  EXPECT_EQ(run("run /nonexistent/case.info").exit_code, 2);
  EXPECT_EQ(run("--help").exit_code, 0);
}

TEST(Cli, PluginsJsonListsEveryBuiltPlugin) {
  const Result r = run("plugins --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto arr = nlohmann::json::parse(r.output);
  ASSERT_TRUE(arr.is_array());
  std::size_t so_files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(ROTORFLOW_BINARY_DIR) / "lib/rotorflow/plugins"))
    so_files += e.path().extension() == ".so";
  EXPECT_EQ(arr.size(), so_files);
  bool found_none = false;
  for (const auto& p : arr) {
    for (const char* key : {"kind", "name", "version", "description", "file"})
      EXPECT_TRUE(p.contains(key) && p[key].is_string() && !p[key].get<std::string>().empty()) << p.dump();
    found_none |= p["kind"] == "turbulence" && p["name"] == "none";
  }
  EXPECT_TRUE(found_none) << r.output;
}

TEST(Cli, DescribeShowsSchemaOrSuggests) {
  const Result ok = run("describe turbulence/none");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("turbulence/none 0.1.0"), std::string::npos) << ok.output;
  const Result bad = run("describe turbulence/nnoe");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("Did you mean 'none'?"), std::string::npos) << bad.output;
  EXPECT_EQ(run("describe roe").exit_code, 2);
}

TEST(Cli, DescribeMarkdownTablesEveryPluginAndCaseKind) {
  const Result one = run("describe --markdown turbulence/none");
  EXPECT_EQ(one.exit_code, 0) << one.output;
  EXPECT_EQ(one.output, "(no parameters)\n");
  const Result kind = run("describe --markdown case/airfoil");
  EXPECT_EQ(kind.exit_code, 0) << kind.output;
  EXPECT_NE(kind.output.find("| `mach` | real |"), std::string::npos) << kind.output;
  const Result all = run("describe --markdown");
  EXPECT_EQ(all.exit_code, 0);
  EXPECT_EQ(all.output.rfind("# Parameters\n", 0), 0u);
  EXPECT_NE(all.output.find("### turbulence/none"), std::string::npos);
  EXPECT_NE(all.output.find("### case/airfoil"), std::string::npos);
  EXPECT_EQ(all.output.find("librf_"), std::string::npos);  // no machine-dependent library paths
}

TEST(Cli, PlotOfAMissingFolderIsBadInput) {
  const Result r = run("plot /nonexistent/out_dir");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("plot: no such output folder /nonexistent/out_dir"), std::string::npos) << r.output;
  EXPECT_EQ(run("plot").exit_code, 2);
}

TEST(Cli, BadInputCorpusExitsTwoWithTheExpectedMessages) {
  const fs::path corpus = fs::path(ROTORFLOW_SOURCE_DIR) / "tests" / "bad_input";
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    const fs::path f = entry.path();
    if (f.extension() != ".info" && f.extension() != ".json") continue;
    ++cases;
    fs::path expected_file = f;
    expected_file += ".expected";
    std::ifstream expected(expected_file);
    ASSERT_TRUE(expected) << "missing " << expected_file;
    std::string args = "run " + f.string() + " --out " + (fs::temp_directory_path() / "rf_bad_input").string();
    // A line "#args ..." in the expected file adds command-line arguments.
    std::string line;
    std::vector<std::string> must_contain;
    while (std::getline(expected, line)) {
      if (line.rfind("#args ", 0) == 0) args += " " + line.substr(6);
      else if (!line.empty()) must_contain.push_back(line);
    }
    const Result r = run(args);
#ifdef ROTORFLOW_SUBSET_BUILD
    // The kind of this file is not part of the subset build (e.g. `rotor` in
    // the sanitizer build): nothing of it can be checked here.
    const bool tests_kind_error = std::any_of(must_contain.begin(), must_contain.end(), [](const std::string& m) {
      return m.find("unknown case kind") != std::string::npos;
    });
    if (!tests_kind_error && r.output.find("unknown case kind '") != std::string::npos) {
      --cases;
      std::cout << "skipped (kind not in this subset build): " << f.filename().string() << "\n";
      continue;
    }
#endif
    EXPECT_EQ(r.exit_code, 2) << f << "\n" << r.output;
    for (const auto& m : must_contain)
      EXPECT_NE(r.output.find(m), std::string::npos) << f << ": expected\n  " << m << "\ngot:\n" << r.output;
  }
  EXPECT_GE(cases, 20) << "the corpus holds fewer than 20 bad case files";
}

TEST(Cli, CheckRunsTheCaseKindsOwnValidation) {
  // Cross-key checks of a case kind (CaseKind::validate) are part of `check`,
  // not only of `run`: an unsorted Mach list of an airfoil table exits 2.
  const fs::path f =
      fs::path(ROTORFLOW_SOURCE_DIR) / "core" / "airfoil_table" / "tests" / "data" / "table_unsorted_machs.info";
  const Result r = run("check " + f.string());
  if (r.output.find("unknown case kind 'airfoil_table'") != std::string::npos)
    GTEST_SKIP() << "this build has no airfoil_table module (ROTORFLOW_ONLY subset)";
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("table.machs: expected strictly increasing values"), std::string::npos) << r.output;
}
