#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <sstream>

#include "rotorflow/core/output.hpp"
#include "rotorflow/sdk/errors.hpp"

namespace fs = std::filesystem;
using namespace rotorflow;

TEST(Output, AtomicWriteReplacesWholeFileAndLeavesNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / "rotorflow_test_output";
  fs::remove_all(dir);
  const fs::path f = dir / "checkpoint.bin";
  write_file_atomic(f, "first");
  write_file_atomic(f, std::string(100000, 'x'));
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), std::string(100000, 'x'));
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

TEST(Output, UnwritableTargetIsAnIoError) {
  EXPECT_THROW(write_file_atomic("/proc/rotorflow_cannot_write/x", "y"), IoError);
}

TEST(Output, CsvRowsMustMatchHeader) {
  const fs::path f = fs::temp_directory_path() / "rotorflow_test.csv";
  CsvWriter w(f, {"a", "b"});
  w.row({1.0, 2.5});
  EXPECT_THROW(w.row({1.0}), IoError);
  w.flush();
  std::ifstream in(f);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header, "a,b");
  EXPECT_EQ(row, "1,2.5");
}

#include "rotorflow/core/csv_columns.hpp"

TEST(Output, CsvHasOneHeaderLineAndNoComment) {
  const fs::path f = fs::temp_directory_path() / "rotorflow_test_header.csv";
  {
    CsvWriter w(f, {"iteration", "residual"});
    w.row({1, 0.5});
  }
  std::ifstream in(f);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "iteration,residual");  // DESIGN.md §5: no comment line before the header
}

TEST(CsvColumns, EveryColumnOfAFolderIsDescribedInTheSummary) {
  const fs::path dir = fs::temp_directory_path() / "rotorflow_csv_columns";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "history.csv") << "iteration,time,residual,cl,cd,cm\n1,0,1,0.1,0.01,0\n";
  std::ofstream(dir / "trim.csv") << "iteration,theta0_deg,F1,F2,jacobian\n";
  std::ofstream(dir / "mine.csv") << "x,unknown_column\n";
  nlohmann::json s = {{"columns", {{"mine.csv", {{"x", "set by the case kind"}}}}}};
  add_csv_columns(s, dir);
  EXPECT_EQ(s["columns"]["history.csv"]["time"], "wall-clock time since the start of the run (s)");
  EXPECT_NE(s["columns"]["history.csv"]["residual"].get<std::string>().find("density residual"), std::string::npos);
  EXPECT_NE(s["columns"]["trim.csv"]["F2"].get<std::string>().find("F_2"), std::string::npos);
  EXPECT_EQ(s["columns"]["mine.csv"]["x"], "set by the case kind");  // a kind's own entry is kept
  // Unsteady history.csv: `time` is physical time.
  EXPECT_EQ(describe_csv_column("history.csv", "time", {"step", "time"}), "physical time t a_inf / c (-)");
  EXPECT_EQ(describe_csv_column("x.csv", "unknown_column", {}), "");
  fs::remove_all(dir);
}

// Issue 18, class 8: a restart continues a CSV after its checkpoint's row.
TEST(Output, CsvResumeKeepsRowsUpToTheCheckpointAndDropsATornLine) {
  const fs::path dir = fs::temp_directory_path() / ("rotorflow_test_resume_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path f = dir / "history.csv";
  std::ofstream(f) << "iteration,cl\n1,0.1\n2,0.2\n3,0.3\n4,0.4\n5,0.";  // torn last line
  {
    CsvWriter w = CsvWriter::resume(f, {"iteration", "cl"}, 3);
    w.row({4, 0.44});
    w.flush();
  }
  std::ifstream in(f);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "iteration,cl\n1,0.1\n2,0.2\n3,0.3\n4,0.44\n");
  // Another header: a fresh file.
  {
    CsvWriter w = CsvWriter::resume(f, {"step", "cl"}, 3);
    w.row({1, 1});
  }
  std::ifstream in2(f);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in2)), {}), "step,cl\n1,1\n");
  fs::remove_all(dir);
}

TEST(Output, OutputFolderIsExclusiveAndClearsLeftovers) {
  const fs::path dir = fs::temp_directory_path() / ("rotorflow_test_folder_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "plots");
  for (const char* f : {"summary.json", "surface.csv", "history.csv", "checkpoint.bin", "checkpoint.bin.tmp.4242",
                        "plots/convergence.png", "notes.txt"})
    std::ofstream(dir / f) << "old";
  {
    const OutputFolder held(dir, /*restarting=*/true);
    EXPECT_FALSE(fs::exists(dir / "summary.json"));
    EXPECT_FALSE(fs::exists(dir / "surface.csv"));
    EXPECT_FALSE(fs::exists(dir / "checkpoint.bin.tmp.4242"));
    EXPECT_FALSE(fs::exists(dir / "plots/convergence.png"));
    EXPECT_TRUE(fs::exists(dir / "history.csv"));  // continued by the restart
    EXPECT_TRUE(fs::exists(dir / "checkpoint.bin"));
    EXPECT_TRUE(fs::exists(dir / "notes.txt"));  // not a result of ours
    // flock locks are per open file description: a second holder in this
    // process is refused as another process would be.
    try {
      const OutputFolder second(dir, false);
      FAIL() << "second holder accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("in use by another run (pid " + std::to_string(::getpid()) + ")"),
                std::string::npos)
          << e.what();
    }
  }
  const OutputFolder again(dir, false);  // released with the first
  EXPECT_FALSE(fs::exists(dir / "history.csv"));
  fs::remove_all(dir);
}
