#include "rotorflow/indicial/response_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/input_file.hpp"

namespace rotorflow::indicial {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(trim(f));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

}  // namespace

ResponseColumns read_response_csv(const std::filesystem::path& file, const std::string& time_column,
                                  const std::string& value_column) {
  const std::string name = file.string();
  // Not a regular file (a FIFO, a directory, /dev/zero): refused before opening.
  require_regular_file(file, "the response file");
  std::ifstream in(file);
  if (!in) throw IoError(fmt::format("{}: cannot open the response file", name));
  std::string line;
  int lineno = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    header = split(t);
    break;
  }
  if (header.empty()) throw IoError(fmt::format("{}: no header line (expected e.g. '{},{}')", name, time_column, value_column));
  const int header_line = lineno;
  auto column = [&](const std::string& c) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == c) return static_cast<int>(i);
    throw IoError(fmt::format("{}:{}: no column '{}' in the header (columns: {})", name, header_line, c, join(header)));
  };
  const int it = column(time_column), iv = column(value_column);
  ResponseColumns out;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> f = split(t);
    if (f.size() != header.size())
      throw IoError(fmt::format("{}:{}: {} fields, the header has {}", name, lineno, f.size(), header.size()));
    auto number = [&](int i) {
      const std::string& txt = f[i];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(txt.c_str(), &end);
      if (txt.empty() || end != txt.c_str() + txt.size() || errno == ERANGE || !std::isfinite(v))
        throw IoError(fmt::format("{}:{}: column '{}': '{}' is not a finite number", name, lineno, header[i], txt));
      return v;
    };
    const double tv = number(it), vv = number(iv);
    if (!out.time.empty() && !(tv > out.time.back()))
      throw IoError(fmt::format("{}:{}: column '{}' = {} does not increase (previous row {})", name, lineno,
                                time_column, tv, out.time.back()));
    out.time.push_back(tv);
    out.value.push_back(vv);
    out.lines.push_back(lineno);
  }
  if (out.time.empty()) throw IoError(fmt::format("{}:{}: no data rows after the header", name, header_line));
  return out;
}

}  // namespace rotorflow::indicial
