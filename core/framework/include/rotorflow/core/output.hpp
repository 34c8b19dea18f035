#pragma once
// Output helpers: atomic files (write temp, fsync, rename) so a crash never
// leaves a half-written checkpoint or summary, and simple CSV writing.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace rotorflow {

// Writes `bytes` to `path` atomically. Throws IoError naming the file.
void write_file_atomic(const std::filesystem::path& path, const std::string& bytes);

// Write errors found where they could not be thrown (a CsvWriter's last
// flush in its destructor), each naming the file and the system's reason;
// returns them and clears the list.
std::vector<std::string> take_output_errors();

// The output folder of one run (DESIGN.md §5), held for the run's lifetime:
// an exclusive lock (a second run into the folder is refused with ConfigError
// naming the holder's pid), leftover `*.tmp.<pid>` files of killed runs
// removed, and the result files of a previous run (summary.json, fields,
// CSVs, plots) removed so none stays beside the new
// run's outputs. Checkpoints stay; so do the time series a restart continues
// (history.csv, loads.csv) when `restarting`.
class OutputFolder {
 public:
  OutputFolder(const std::filesystem::path& dir, bool restarting);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path dir_;
  int fd_ = -1;
};

// Streams rows to a CSV file: one header line, then data, no comment lines
// (DESIGN.md §5). What the columns mean goes to summary.json → columns, from
// the dictionary in csv_columns.hpp. Throws IoError if it cannot open, and
// IoError with the system's reason (e.g. "No space left on device") when a
// row or a flush cannot be written.
class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns);
  // Continues `path` after a restart: keeps its header and the rows whose
  // first column is <= `last_kept` (rows a killed run wrote past its
  // checkpoint, and a torn last line, are dropped), then appends. A missing
  // file or one with another header starts afresh.
  static CsvWriter resume(const std::filesystem::path& path, const std::vector<std::string>& columns,
                          double last_kept);
  void row(const std::vector<double>& values);
  void flush();
  // Flushes; a failure here cannot throw, so it is recorded for
  // take_output_errors() (the CLI fails the run with it: a full disk must not
  // exit 0).
  ~CsvWriter();
  CsvWriter(CsvWriter&&) = default;
  CsvWriter& operator=(CsvWriter&&) = default;

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::size_t columns_;
  CsvWriter(const std::filesystem::path& path, std::size_t columns, std::ios::openmode mode);
};

}  // namespace rotorflow
