#pragma once
// What the columns of the CSV outputs mean, with their units (DESIGN.md §5:
// every *.csv is one header line and data, no comment lines; the meanings go to
// summary.json → columns). One dictionary for every case kind, so a new CSV
// documents its columns here once and each run's summary carries them.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rotorflow {

// Meaning and unit of `column` of the CSV file named `file` (a file name such
// as "history.csv"), given the file's whole header (some files share a name
// across case kinds, e.g. history.csv of steady and of unsteady runs). Empty
// when the dictionary does not know the column.
std::string describe_csv_column(const std::string& file, const std::string& column,
                                const std::vector<std::string>& header);

// The header line of a CSV file split at commas; empty if unreadable.
std::vector<std::string> read_csv_header(const std::filesystem::path& file);

// {"history.csv": {"iteration": "...", ...}, ...} for every *.csv directly in
// `dir`. A column the dictionary does not know is described as "(undocumented)".
nlohmann::json csv_columns(const std::filesystem::path& dir);

// Adds csv_columns(dir) to summary["columns"]; entries a case kind wrote
// itself are kept.
void add_csv_columns(nlohmann::json& summary, const std::filesystem::path& dir);

}  // namespace rotorflow
