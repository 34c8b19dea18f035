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

#include "rotorflow/core/plot_png.hpp"

TEST(Plots, PngHasSignatureHeaderAndExpectedSize) {
  PlotSpec spec;
  spec.title = "test";
  spec.width = 120;
  spec.height = 80;
  spec.series.push_back({{0, 1, 2}, {1, 4, 9}, "y"});
  const Image img = render_plot(spec);
  ASSERT_EQ(img.rgb.size(), 3u * 120 * 80);
  // Something was drawn: not every pixel is white.
  EXPECT_NE(std::count(img.rgb.begin(), img.rgb.end(), 255), static_cast<long>(img.rgb.size()));
  const fs::path f = fs::temp_directory_path() / "rotorflow_plot.png";
  write_png(f, img);
  std::ifstream in(f, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 33u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  auto u32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) | (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) | static_cast<unsigned char>(bytes[at + 3]);
  };
  EXPECT_EQ(u32(16), 120u);
  EXPECT_EQ(u32(20), 80u);
  // Stored deflate: the file holds the raw scanlines plus fixed overhead.
  const std::size_t raw = 80 * (1 + 3 * 120);
  EXPECT_EQ(bytes.size(), 8 + 25 + 12 + 2 + 5 * ((raw + 65534) / 65535) + raw + 4 + 12);
}

TEST(Plots, StandardPlotsFromHistoryAndSurface) {
  const fs::path dir = fs::temp_directory_path() / "rotorflow_plots_run";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "history.csv") << "iteration,time,residual,cl,cd,cm\n1,0,1,0.1,0.01,0\n2,0,0.1,0.2,0.01,0\n";
  std::ofstream(dir / "surface.csv") << "x,y,z,cp,cf\n0,0,0,1,0\n0.5,0.1,0,-0.5,0\n";
  const auto files = write_standard_plots(dir);
  EXPECT_EQ(files.size(), 3u);
  for (const auto& f : files) EXPECT_TRUE(fs::file_size(f) > 1000) << f;
  fs::remove_all(dir);
}

// Issue 18, class 8: a restart continues a CSV after its checkpoint's row.
TEST(Output, CsvResumeKeepsRowsUpToTheCheckpointAndDropsATornLine) {
  const fs::path dir = fs::temp_directory_path() / ("rotorflow_test_resume_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path f = dir / "history.csv";
  std::ofstream(f) << "# comment\niteration,cl\n1,0.1\n2,0.2\n3,0.3\n4,0.4\n5,0.";  // torn last line
  {
    CsvWriter w = CsvWriter::resume(f, {"iteration", "cl"}, 3, "comment");
    w.row({4, 0.44});
    w.flush();
  }
  std::ifstream in(f);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "# comment\niteration,cl\n1,0.1\n2,0.2\n3,0.3\n4,0.44\n");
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
