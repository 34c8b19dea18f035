// The `rotorflow` executable: exit codes (0 ok, 1 run failed, 2 bad input or
// usage), `plugins --json`, `describe`, and the corpus of bad case files in
// tests/bad_input (each FILE.info with FILE.expected: lines the error output must
// contain, and directives: see below), every one of which must exit 2 (or the
// exit code its file names) without crashing.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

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

Result run_shell(const std::string& shell_command) {
  const std::string cmd = shell_command + " 2>&1";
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

Result run(const std::string& args) { return run_shell(std::string(ROTORFLOW_EXE) + " " + args); }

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
    // Lines of the expected file: "#args ..." adds command-line arguments,
    // "#command check" checks instead of running, "#exit N" expects another
    // exit code than 2, "#absent TEXT" must not appear in the output (e.g.
    // lines of a foreign file); every other line must appear.
    std::string extra, command = "run";
    int exit_code = 2;
    std::string line;
    std::vector<std::string> must_contain, must_not_contain;
    while (std::getline(expected, line)) {
      if (line.rfind("#args ", 0) == 0) extra += " " + line.substr(6);
      else if (line.rfind("#command ", 0) == 0) command = line.substr(9);
      else if (line.rfind("#exit ", 0) == 0) exit_code = std::stoi(line.substr(6));
      else if (line.rfind("#absent ", 0) == 0) must_not_contain.push_back(line.substr(8));
      else if (!line.empty()) must_contain.push_back(line);
    }
    std::string args = command + " " + f.string();
    // One folder per test process: runs lock their output folder, and other
    // builds' suites may run the corpus at the same time.
    if (command == "run")
      args += " --out " + (fs::temp_directory_path() / ("rf_bad_input_" + std::to_string(::getpid()))).string();
    args += extra;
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
    EXPECT_EQ(r.exit_code, exit_code) << f << "\n" << r.output;
    for (const auto& m : must_contain)
      EXPECT_NE(r.output.find(m), std::string::npos) << f << ": expected\n  " << m << "\ngot:\n" << r.output;
    for (const auto& m : must_not_contain)
      EXPECT_EQ(r.output.find(m), std::string::npos) << f << ": must not print\n  " << m << "\ngot:\n" << r.output;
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

// ---- Issue 18: inputs the corpus cannot hold as files, and output folders ----

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rf_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A small steady Euler case (129 x 33 C-mesh) that runs in about a second.
std::string small_case(const std::string& name, int iterations, int every) {
  return "case { name " + name + " }\n"
         "geometry { type airfoil; airfoil naca0012 }\n"
         "mesh { type c_mesh; wrap 129; normal 33; farfield_chords 20 }\n"
         "flow { mach 0.5; alpha_deg 1 }\n"
         "flux { plugin roe; limiter koren }\n"
         "turbulence { plugin none }\n"
         "solver { mode steady; cfl 20; max_iterations " + std::to_string(iterations) + "; residual_drop 12 }\n"
         "output { every " + std::to_string(every) + "; plot3d false; vtk false }\n";
}

// Iteration numbers (first column) of a history.csv.
std::vector<int> history_iterations(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::vector<int> it;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("iteration", 0) == 0) continue;
    it.push_back(std::stoi(line.substr(0, line.find(','))));
  }
  return it;
}

bool has_kind(const std::string& kind) {
  return run("describe case/" + kind).exit_code == 0;
}

}  // namespace

TEST(CliReliability, HundredThousandNestedLevelsAreRefusedNotACrash) {
  const fs::path d = fresh_dir("nesting");
  std::string info = "case { name deep }\nflow {";
  std::string json = "{\"case\": {\"name\": \"deep\"}, \"flow\": ";
  for (int i = 0; i < 100000; ++i) {
    info += " a {";
    json += "[";
  }
  for (int i = 0; i < 100000; ++i) {
    info += " }";
    json += "]";
  }
  info += " }\n";
  json += "}\n";
  write_text(d / "deep.info", info);
  write_text(d / "deep.json", json);
  for (const char* f : {"deep.info", "deep.json"}) {
    const Result r = run("check " + (d / f).string());
    EXPECT_EQ(r.exit_code, 2) << f << "\n" << r.output.substr(0, 2000);
    EXPECT_NE(r.output.find("nested deeper than 64 levels"), std::string::npos) << r.output.substr(0, 2000);
  }
}

TEST(CliReliability, FifosAreRefusedNotWaitedOn) {
  const fs::path d = fresh_dir("fifo");
  const fs::path fifo = d / "pipe.info";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  Result r = run("check " + fifo.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("a FIFO (named pipe), not a regular file"), std::string::npos) << r.output;
  // A FIFO as the grid and as the checkpoint.
  const fs::path grid = d / "grid.p2dfmt";
  ASSERT_EQ(::mkfifo(grid.c_str(), 0644), 0);
  std::string text = small_case("fifo", 5, 5);
  text.replace(text.find("type c_mesh; wrap 129; normal 33; farfield_chords 20"),
               std::string("type c_mesh; wrap 129; normal 33; farfield_chords 20").size(), "type plot3d; file grid.p2dfmt");
  write_text(d / "fifo_grid.info", text);
  r = run("check " + (d / "fifo_grid.info").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("mesh.file: " + grid.string() + ": cannot open file: a FIFO"), std::string::npos) << r.output;
  write_text(d / "ok.info", small_case("fifo_ckpt", 5, 5));
  r = run("run " + (d / "ok.info").string() + " --out " + (d / "out").string() + " --restart " + grid.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--restart: " + grid.string() + ": cannot open checkpoint: a FIFO"), std::string::npos)
      << r.output;
}

TEST(CliReliability, PluginFolderWithASymlinkLoopIsBadInput) {
  const fs::path d = fresh_dir("loop");
  fs::create_symlink(d / "loop", d / "loop");
  const Result r = run("plugins --plugin-path " + (d / "loop").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("plugin folder " + (d / "loop").string()), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}

TEST(CliReliability, NonUtf8CaseNameAndMessageStillWriteTheSummary) {
  if (!has_kind("airfoil")) GTEST_SKIP() << "no airfoil kind in this build";
  const fs::path d = fresh_dir("latin1");
  std::string text = small_case("caf\xe9", 5, 5);
  write_text(d / "latin1.info", text);
  // A restart file that is not a checkpoint, with a Latin-1 name: the run
  // fails (bad input) and its message carries the byte.
  const fs::path bad = d / "caf\xe9.bin";
  write_text(bad, "not a checkpoint");
  const Result r = run("run " + (d / "latin1.info").string() + " --out " + (d / "out").string() + " --restart '" +
                       bad.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const std::string summary = read_text(d / "out" / "summary.json");
  ASSERT_FALSE(summary.empty()) << r.output;
  const auto j = nlohmann::json::parse(summary);
  EXPECT_EQ(j["status"], "failed");
  EXPECT_TRUE(j.contains("error")) << summary;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}

TEST(CliReliability, SecondRunIntoALockedFolderIsRefusedNamingTheHolder) {
  if (!has_kind("airfoil")) GTEST_SKIP() << "no airfoil kind in this build";
  const fs::path d = fresh_dir("lock");
  write_text(d / "c.info", small_case("lock", 5, 5));
  fs::create_directories(d / "out");
  // This process holds the folder as a running rotorflow would.
  const int fd = ::open((d / "out" / ".rotorflow.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string pid = std::to_string(::getpid()) + "\n";
  ASSERT_EQ(::write(fd, pid.data(), pid.size()), static_cast<ssize_t>(pid.size()));
  const Result r = run("run " + (d / "c.info").string() + " --out " + (d / "out").string());
  ::close(fd);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("in use by another run (pid " + std::to_string(::getpid()) + ")"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(d / "out" / "history.csv"));
}

TEST(CliReliability, TwoConcurrentRunsIntoOneFolderOneRefused) {
  if (!has_kind("airfoil")) GTEST_SKIP() << "no airfoil kind in this build";
  const fs::path d = fresh_dir("two_runs");
  write_text(d / "c.info", small_case("two", 100, 100));
  const std::string cmd = "run " + d.string() + "/c.info --quiet --out " + (d / "out").string();
  // Both started at once; exactly one holds the folder.
  const std::string exe = ROTORFLOW_EXE;
  const Result r = run_shell("(" + exe + " " + cmd + " > " + (d / "a.log").string() + " 2>&1; echo $? > " +
                             (d / "a.rc").string() + ") & (" + exe + " " + cmd + " > " + (d / "b.log").string() +
                             " 2>&1; echo $? > " + (d / "b.rc").string() + "); wait");
  (void)r;
  const int a = std::stoi(read_text(d / "a.rc")), b = std::stoi(read_text(d / "b.rc"));
  EXPECT_TRUE((a == 0 && b == 2) || (a == 2 && b == 0))
      << a << " " << b << "\n" << read_text(d / "a.log") << read_text(d / "b.log");
  const std::string refused = read_text(d / (a == 2 ? "a.log" : "b.log"));
  EXPECT_NE(refused.find("in use by another run (pid "), std::string::npos) << refused;
  const auto it = history_iterations(d / "out" / "history.csv");
  ASSERT_FALSE(it.empty());
  for (std::size_t k = 0; k < it.size(); ++k) EXPECT_EQ(it[k], it[0] + static_cast<int>(k)) << "torn or mixed history";
}

TEST(CliReliability, RestartIntoItsOwnFolderContinuesTheHistory) {
  if (!has_kind("airfoil")) GTEST_SKIP() << "no airfoil kind in this build";
  const fs::path d = fresh_dir("restart");
  const fs::path out = d / "out";
  fs::create_directories(out);
  // Leftovers of an earlier, killed run: a temporary and a stale summary.
  write_text(out / "checkpoint.bin.tmp.99999", "partial");
  write_text(out / "summary.json", "{\"case\": \"stale\"}\n");
  write_text(out / "surface.csv", "stale\n");
  write_text(d / "c.info", small_case("restart", 20, 10));
  Result r = run("run " + (d / "c.info").string() + " --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "checkpoint.bin.tmp.99999"));
  EXPECT_EQ(read_text(out / "summary.json").find("stale"), std::string::npos);
  const auto first = history_iterations(out / "history.csv");
  ASSERT_FALSE(first.empty());
  // Rows a killed run wrote past its checkpoint are dropped on restart.
  r = run("run " + (d / "c.info").string() + " --quiet --out " + out.string() + " --restart " +
          (out / "checkpoint.bin").string() + " --set solver.max_iterations=30");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto it = history_iterations(out / "history.csv");
  ASSERT_FALSE(it.empty());
  EXPECT_EQ(it.front(), first.front());
  EXPECT_EQ(it.back(), 30);
  for (std::size_t k = 1; k < it.size(); ++k) EXPECT_EQ(it[k], it[k - 1] + 1) << "history not continuous at row " << k;
  // A restart at or past the iteration limit has nothing to run: refused, not zero forces.
  r = run("run " + (d / "c.info").string() + " --quiet --out " + (d / "out2").string() + " --restart " +
          (out / "checkpoint.bin").string() + " --set solver.max_iterations=30");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("at or past solver.max_iterations = 30"), std::string::npos) << r.output;
}

TEST(CliReliability, FullDiskIsAnErrorWithTheSystemsReason) {
  if (!has_kind("airfoil")) GTEST_SKIP() << "no airfoil kind in this build";
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  const fs::path d = fresh_dir("full");
  fs::create_directories(d / "out");
  fs::create_symlink("/dev/full", d / "out" / "history.csv");
  write_text(d / "c.info", small_case("full", 5, 5));
  const Result r = run("run " + (d / "c.info").string() + " --quiet --out " + (d / "out").string());
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  // A small CSV written at the end fails only at its last flush (in the
  // writer's destructor): recorded there, and the run still fails with it.
  fs::remove(d / "out" / "history.csv");
  fs::create_symlink("/dev/full", d / "out" / "surface.csv");
  const Result s = run("run " + (d / "c.info").string() + " --quiet --out " + (d / "out").string());
  EXPECT_EQ(s.exit_code, 2) << s.output;
  EXPECT_NE(s.output.find("surface.csv: No space left on device"), std::string::npos) << s.output;
}
