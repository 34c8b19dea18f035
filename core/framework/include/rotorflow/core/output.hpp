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

// Streams rows to a CSV file: one header line, then data, no comment lines
// (DESIGN.md §5). What the columns mean goes to summary.json → columns, from
// the dictionary in csv_columns.hpp. Throws IoError if it cannot open.
class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns);
  void row(const std::vector<double>& values);
  void flush() { out_.flush(); }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::size_t columns_;
};

}  // namespace rotorflow
