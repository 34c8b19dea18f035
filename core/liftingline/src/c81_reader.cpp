// C81 reader: fixed 7-column fields, continuation lines for more than 9 Mach
// numbers, every malformed entry reported as FILE:LINE:COLUMN.
#include <cmath>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "rotorflow/liftingline/c81_table.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/input_file.hpp"

namespace rotorflow::liftingline {
namespace {

constexpr int kField = 7;           // F7.0
constexpr int kPerLine = 9;         // values per line after the 7-column lead
constexpr int kCountsColumn = 30;   // 0-based start of the six I2 counts

bool blank(const std::string& s) {
  for (char ch : s)
    if (ch != ' ' && ch != '\t') return false;
  return true;
}

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::string rtrim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

class Reader {
 public:
  Reader(const std::string& text, std::string name) : name_(std::move(name)) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files
      for (char& ch : line)
        if (ch == '\t') fail(lines_.size(), static_cast<int>(&ch - line.data()),
                             "tab character: C81 fields are fixed-width columns, use blanks");
      lines_.push_back(line);
    }
  }

  [[noreturn]] void fail(std::size_t line, int column0, const std::string& what) const {
    throw IoError(fmt::format("{}:{}:{}: {}", name_, line + 1, column0 + 1, what));
  }

  const std::vector<std::string>& lines() const { return lines_; }

  // Field of `width` columns starting at 0-based `col`, blank-padded.
  std::string field(std::size_t line, int col, int width) const {
    const std::string& l = lines_[line];
    if (static_cast<std::size_t>(col) >= l.size()) return std::string(width, ' ');
    std::string f = l.substr(col, width);
    f.resize(width, ' ');
    return f;
  }

  double real(std::size_t line, int col, const char* what) const {
    std::string f = trim(field(line, col, kField));
    if (f.empty()) fail(line, col, fmt::format("missing {} (blank field in columns {}-{})", what, col + 1, col + kField));
    const char* begin = f.c_str();
    char* end = nullptr;
    double v = std::strtod(begin, &end);
    if (end == begin || *end != '\0')
      fail(line, col, fmt::format("cannot read '{}' as {} (columns {}-{}; a value split across "
                                  "columns means the file is not fixed-width)",
                                  f, what, col + 1, col + kField));
    if (!std::isfinite(v))
      fail(line, col, fmt::format("'{}' is not a finite {} (columns {}-{})", f, what, col + 1, col + kField));
    return v;
  }

  // Counts in columns 31-42: nullopt-like false if the line is not a title line.
  bool counts(std::size_t line, int out[6]) const {
    const std::string& l = lines_[line];
    if (l.size() < static_cast<std::size_t>(kCountsColumn + 12)) return false;
    for (int k = 0; k < 6; ++k) {
      std::string f = trim(l.substr(kCountsColumn + 2 * k, 2));
      if (f.empty()) return false;
      for (char ch : f)
        if (!std::isdigit(static_cast<unsigned char>(ch))) return false;
      out[k] = std::stoi(f);
      if (out[k] < 1) return false;
    }
    return blank(l.substr(kCountsColumn + 12));
  }

  void expect_line(std::size_t line, const char* what) const {
    if (line >= lines_.size())
      fail(lines_.size() == 0 ? 0 : lines_.size() - 1, 0,
           fmt::format("file ends early: expected {} on line {}", what, line + 1));
  }

  void expect_blank_lead(std::size_t line, const char* what) const {
    if (!blank(field(line, 0, kField)))
      fail(line, 0, fmt::format("columns 1-7 of {} must be blank (7X); found '{}'", what,
                                trim(field(line, 0, kField))));
  }

  void expect_nothing_after(std::size_t line, int col) const {
    const std::string& l = lines_[line];
    if (l.size() > static_cast<std::size_t>(col) && !blank(l.substr(col)))
      fail(line, col, fmt::format("unexpected text '{}' after the last field (column {} on)",
                                  trim(l.substr(col)), col + 1));
  }

  // Reads `n` values laid out as (7X,9F7.0) from line `line` on; returns next line.
  std::size_t values_7x(std::size_t line, int n, std::vector<double>& out, const char* what,
                        bool first_has_lead) {
    int done = 0;
    bool first = true;
    while (done < n) {
      expect_line(line, what);
      if (!(first && first_has_lead)) expect_blank_lead(line, first ? what : "a continuation line");
      int here = std::min(kPerLine, n - done);
      for (int k = 0; k < here; ++k) out.push_back(real(line, kField * (k + 1), what));
      expect_nothing_after(line, kField * (here + 1));
      done += here;
      ++line;
      first = false;
    }
    return line;
  }

  std::size_t coefficient(std::size_t line, int n_mach, int n_alpha, const char* name,
                          C81Coefficient& c) {
    const std::string mach_what = fmt::format("{} Mach number", name);
    const std::size_t mach_line = line;
    line = values_7x(line, n_mach, c.mach, mach_what.c_str(), false);
    for (int j = 1; j < n_mach; ++j)
      if (!(c.mach[j] > c.mach[j - 1]))
        fail(mach_line + j / kPerLine, kField * (j % kPerLine + 1),
             fmt::format("{} Mach numbers must increase: {} after {}", name, c.mach[j], c.mach[j - 1]));
    const std::string value_what = fmt::format("{} value", name);
    for (int i = 0; i < n_alpha; ++i) {
      expect_line(line, fmt::format("{} row {} of {}", name, i + 1, n_alpha).c_str());
      const std::size_t row_line = line;
      double a = real(line, 0, "angle of attack (deg)");
      if (!c.alpha_deg.empty() && !(a > c.alpha_deg.back()))
        fail(line, 0, fmt::format("{} angles of attack must increase: {} after {} (row {} of {}; "
                                  "a wrong NA count in the title line also gives this)",
                                  name, a, c.alpha_deg.back(), i + 1, n_alpha));
      if (a < -180.0 || a > 180.0)
        fail(line, 0, fmt::format("{} angle of attack {} outside -180..180 deg", name, a));
      c.alpha_deg.push_back(a);
      line = values_7x(line, n_mach, c.values, value_what.c_str(), true);
      (void)row_line;
    }
    return line;
  }

 private:
  std::string name_;
  std::vector<std::string> lines_;
};

}  // namespace

C81Table parse_c81(const std::string& text, const std::string& name, const C81ReadOptions& options) {
  Reader r(text, name);
  const auto& lines = r.lines();
  if (lines.empty()) r.fail(0, 0, "empty file: expected the C81 title line");

  int n[6] = {0, 0, 0, 0, 0, 0};
  std::size_t title = 0;
  if (!r.counts(0, n)) {
    // Not a standard first line: is it the variant with extra header lines?
    std::size_t found = 0;
    const std::size_t limit = std::min<std::size_t>(lines.size(), options.max_preamble_lines + 1);
    for (std::size_t k = 1; k < limit && found == 0; ++k)
      if (r.counts(k, n)) found = k;
    if (found == 0)
      r.fail(0, kCountsColumn,
             fmt::format("expected the C81 title line: title in columns 1-30, then six 2-digit "
                         "counts NML NAL NMD NAD NMM NAM in columns 31-42; found '{}'",
                         rtrim(lines[0])));
    if (!options.allow_preamble)
      r.fail(0, 0, fmt::format("line 1 is not a C81 title line; line {} is, after {} extra header "
                               "lines (the OpenCOPTER/MBDyn variant); this reader was asked for "
                               "the standard format only (C81ReadOptions::allow_preamble)",
                               found + 1, found));
    title = found;
  }

  C81Table t;
  for (std::size_t k = 0; k < title; ++k) t.preamble.push_back(lines[k]);
  t.title = rtrim(lines[title].substr(0, kCountsColumn));
  std::size_t line = title + 1;
  line = r.coefficient(line, n[0], n[1], "CL", t.cl);
  line = r.coefficient(line, n[2], n[3], "CD", t.cd);
  line = r.coefficient(line, n[4], n[5], "CM", t.cm);
  for (; line < lines.size(); ++line)
    if (!blank(lines[line]))
      r.fail(line, 0, fmt::format("unexpected text after the CM table: '{}' (the counts in the "
                                  "title line say {} CM rows)", rtrim(lines[line]), n[5]));
  return t;
}

C81Table read_c81(const std::filesystem::path& file, const C81ReadOptions& options) {
  // Not a regular file (a FIFO, a directory, /dev/zero): refused before opening.
  require_regular_file(file, "C81 airfoil table");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot open C81 airfoil table", file.string()));
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_c81(ss.str(), file.string(), options);
}

}  // namespace rotorflow::liftingline
