#include <gtest/gtest.h>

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
