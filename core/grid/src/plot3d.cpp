// PLOT3D grid and solution files: formatted and unformatted (Fortran record
// markers), single and multi-block, 2-D and 3-D.
#include "rotorflow/grid/plot3d.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/input_file.hpp"

namespace rotorflow::grid {

namespace {

std::string read_all(const std::filesystem::path& file) {
  // Not a regular file (a FIFO, a directory, /dev/zero): refused before opening.
  require_regular_file(file, "PLOT3D file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot open", file.string()));
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool looks_binary(const std::string& bytes) {
  const std::size_t n = std::min<std::size_t>(bytes.size(), 256);
  for (std::size_t k = 0; k < n; ++k) {
    const auto c = static_cast<unsigned char>(bytes[k]);
    if (c == 0 || (c < 32 && c != '\n' && c != '\r' && c != '\t')) return true;
  }
  return false;
}

// Positive orientation of a 2-D block: sum of the cells' signed areas in (x, y).
double signed_area_2d(const std::vector<double>& x, const std::vector<double>& y, int ni, int nj) {
  double a = 0;
  for (int j = 0; j + 1 < nj; ++j)
    for (int i = 0; i + 1 < ni; ++i) {
      const auto n0 = static_cast<std::size_t>(i + ni * j), n1 = n0 + 1, n2 = n0 + ni + 1, n3 = n0 + ni;
      a += 0.5 * ((x[n2] - x[n0]) * (y[n3] - y[n1]) - (y[n2] - y[n0]) * (x[n3] - x[n1]));
    }
  return a;
}

// A 2-D PLOT3D block as one cell layer: k = 0 at z = 0, k = 1 at z = +-1 so the
// (i, j, k) system is right-handed and volumes are positive.
Block block_from_2d(int ni, int nj, std::vector<double> x, std::vector<double> y) {
  Block b;
  b.resize_nodes(ni, nj, 2);
  const std::size_t n = static_cast<std::size_t>(ni) * nj;
  const double zspan = signed_area_2d(x, y, ni, nj) >= 0 ? 1.0 : -1.0;
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t m = 0; m < n; ++m) {
      b.x[m + k * n] = x[m];
      b.y[m + k * n] = y[m];
      b.z[m + k * n] = k * zspan;
    }
  return b;
}

void add_two_d_patches(Grid& g) {
  for (std::size_t bi = 0; bi < g.blocks.size(); ++bi) {
    if (g.blocks[bi].nk != 2) continue;
    for (Face f : {Face::KMin, Face::KMax}) {
      BoundaryPatch p;
      p.block = static_cast<int>(bi);
      p.face = f;
      p.begin = {0, 0};
      p.end = {g.blocks[bi].ni - 1, g.blocks[bi].nj - 1};
      p.type = BcType::TwoD;
      p.family = "span";
      g.patches.push_back(p);
    }
  }
}

// ---------------------------------------------------------------------------
// Formatted.

struct Token {
  const char* begin;
  std::size_t len;
  int line;
};

std::vector<Token> tokenize(const std::string& s) {
  std::vector<Token> t;
  int line = 1;
  std::size_t k = 0;
  const std::size_t n = s.size();
  while (k < n) {
    const char c = s[k];
    if (c == '\n') {
      ++line;
      ++k;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == ',') {
      ++k;
    } else {
      const std::size_t b = k;
      while (k < n && s[k] != ' ' && s[k] != '\t' && s[k] != '\r' && s[k] != '\n' && s[k] != ',') ++k;
      t.push_back({s.data() + b, k - b, line});
    }
  }
  return t;
}

double token_real(const std::filesystem::path& f, const Token& t) {
  char buf[64];
  if (t.len >= sizeof buf)
    throw IoError(fmt::format("{}:{}: number too long: '{}'", f.string(), t.line, std::string(t.begin, t.len)));
  std::memcpy(buf, t.begin, t.len);
  buf[t.len] = '\0';
  for (std::size_t k = 0; k < t.len; ++k)
    if (buf[k] == 'D' || buf[k] == 'd') buf[k] = 'e';
  char* end = nullptr;
  const double v = std::strtod(buf, &end);
  if (end != buf + t.len || !std::isfinite(v))
    throw IoError(fmt::format("{}:{}: expected a number, got '{}'", f.string(), t.line, std::string(t.begin, t.len)));
  return v;
}

long token_int(const std::filesystem::path& f, const Token& t, const char* what) {
  const std::string s(t.begin, t.len);
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || v <= 0)
    throw IoError(fmt::format("{}:{}: expected a positive integer ({}), got '{}'", f.string(), t.line, what, s));
  return v;
}

Grid read_formatted(const std::filesystem::path& file, const std::string& bytes) {
  const auto tok = tokenize(bytes);
  if (tok.empty()) throw IoError(fmt::format("{}:1: empty PLOT3D file", file.string()));
  int first_line_count = 0;
  while (first_line_count < static_cast<int>(tok.size()) && tok[first_line_count].line == tok[0].line)
    ++first_line_count;
  std::size_t pos = 0;
  long nb = 1;
  int ndim = 0;
  if (first_line_count == 1) {
    nb = token_int(file, tok[0], "number of blocks");
    // Each block needs at least its dimensions: a count beyond the file's
    // values is a bad header, not an allocation (nor an overflow of nb * 3).
    if (static_cast<std::size_t>(nb) > tok.size())
      throw IoError(fmt::format("{}:{}: block count {} is more than the {} values the file holds", file.string(),
                                tok[0].line, nb, tok.size()));
    pos = 1;
  } else if (first_line_count == 2 || first_line_count == 3) {
    ndim = first_line_count;  // single block without a block count
  } else {
    throw IoError(fmt::format("{}:{}: expected the block count or 'ni nj [nk]', got {} values on the line",
                              file.string(), tok[0].line, first_line_count));
  }
  // Dimensionality of a multi-block file: the one that makes the counts add up.
  auto total_for = [&](int nd, std::vector<std::array<long, 3>>& dims) -> std::size_t {
    dims.clear();
    if (pos + static_cast<std::size_t>(nb * nd) > tok.size()) return 0;
    std::size_t total = 0;
    for (long b = 0; b < nb; ++b) {
      std::array<long, 3> d{1, 1, 1};
      for (int a = 0; a < nd; ++a) {
        const Token& t = tok[pos + static_cast<std::size_t>(b * nd + a)];
        const std::string s(t.begin, t.len);
        if (s.find_first_not_of("0123456789") != std::string::npos) return 0;
        if (s.size() > 9)
          throw IoError(fmt::format("{}:{}: block dimension {} is out of range (at most 999999999)", file.string(),
                                    t.line, s));
        d[a] = std::stol(s);
        if (d[a] <= 0) return 0;
      }
      dims.push_back(d);
      // In double: three 9-digit dimensions overflow 64 bits; more values than
      // the file holds cannot add up.
      const double n = static_cast<double>(nd) * static_cast<double>(d[0]) * static_cast<double>(d[1]) *
                       static_cast<double>(d[2]);
      if (n > static_cast<double>(tok.size())) return 0;
      total += static_cast<std::size_t>(n);
    }
    return total;
  };
  std::vector<std::array<long, 3>> dims;
  if (ndim == 0) {
    for (int nd : {3, 2}) {
      if (const auto need = total_for(nd, dims); need > 0 && pos + nb * nd + need == tok.size()) {
        ndim = nd;
        break;
      }
    }
    if (ndim == 0) {
      const auto need3 = total_for(3, dims);
      const auto need2 = total_for(2, dims);
      throw IoError(fmt::format("{}:{}: {} block(s): the file holds {} values after the header, expected {} (3-D) "
                                "or {} (2-D)", file.string(), tok[0].line, nb,
                                // never negative (an unsigned wrap printed 18446744073709551615)
                                tok.size() > pos + nb * 3 ? tok.size() - pos - nb * 3 : 0, need3,
                                need2));
    }
  } else {
    for (int a = 0; a < ndim; ++a) token_int(file, tok[a], "block dimension");
    const auto need = total_for(ndim, dims);
    // need == 0: the dimensions ask for more values than the file holds (found
    // by the PLOT3D fuzz target: "3 1" read six values past the end).
    if (need == 0 || pos + ndim + need != tok.size()) {
      if (dims.empty())
        throw IoError(fmt::format("{}:{}: bad block dimensions", file.string(), tok[0].line));
      const double want = static_cast<double>(ndim) * static_cast<double>(dims[0][0]) *
                          static_cast<double>(dims[0][1]) * static_cast<double>(dims[0][2]);
      throw IoError(fmt::format("{}:{}: block of {} x {} x {} needs {:.0f} values, the file holds {}", file.string(),
                                tok[0].line, dims[0][0], dims[0][1], dims[0][2], want, tok.size() - ndim));
    }
  }
  pos += static_cast<std::size_t>(nb * ndim);
  Grid g;
  for (long b = 0; b < nb; ++b) {
    const auto [ni, nj, nk] = dims[b];
    const std::size_t n = static_cast<std::size_t>(ni) * nj * nk;
    std::vector<double> c[3];
    for (int a = 0; a < ndim; ++a) {
      c[a].resize(n);
      for (std::size_t m = 0; m < n; ++m) c[a][m] = token_real(file, tok[pos++]);
    }
    Block blk;
    if (ndim == 2) {
      blk = block_from_2d(static_cast<int>(ni), static_cast<int>(nj), std::move(c[0]), std::move(c[1]));
    } else {
      blk.ni = static_cast<int>(ni);
      blk.nj = static_cast<int>(nj);
      blk.nk = static_cast<int>(nk);
      blk.x = std::move(c[0]);
      blk.y = std::move(c[1]);
      blk.z = std::move(c[2]);
    }
    blk.name = fmt::format("block{}", b + 1);
    g.blocks.push_back(std::move(blk));
  }
  if (ndim == 2) add_two_d_patches(g);
  return g;
}

// ---------------------------------------------------------------------------
// Unformatted with Fortran record markers.

class RecordReader {
 public:
  RecordReader(const std::filesystem::path& f, const std::string& bytes) : file_(f), b_(bytes) {
    // Endianness from the first marker: a plausible small length.
    const std::uint32_t m = raw32(0, false);
    swap_ = !(m > 0 && m < (1u << 24)) && raw32(0, true) > 0 && raw32(0, true) < (1u << 24);
  }
  bool at_end() const { return pos_ >= b_.size(); }
  // Returns the payload range [offset, offset + length) of the next record.
  std::pair<std::size_t, std::size_t> next() {
    if (pos_ + 4 > b_.size()) fail(pos_, "unexpected end of file (record marker)");
    const std::uint32_t len = raw32(pos_, swap_);
    const std::size_t start = pos_ + 4;
    if (start + len + 4 > b_.size()) fail(pos_, fmt::format("record of {} bytes runs past the end of the file", len));
    if (raw32(start + len, swap_) != len)
      fail(start + len, fmt::format("record markers do not match ({} vs {})", len, raw32(start + len, swap_)));
    pos_ = start + len + 4;
    return {start, len};
  }
  std::int32_t int32(std::size_t off) const { return static_cast<std::int32_t>(raw32(off, swap_)); }
  double real(std::size_t off, int bytes) const {
    if (bytes == 8) {
      std::uint64_t u;
      std::memcpy(&u, b_.data() + off, 8);
      if (swap_) u = __builtin_bswap64(u);
      return std::bit_cast<double>(u);
    }
    const std::uint32_t u = raw32(off, swap_);
    return static_cast<double>(std::bit_cast<float>(u));
  }
  [[noreturn]] void fail(std::size_t off, const std::string& what) const {
    throw IoError(fmt::format("{}: byte {}: {}", file_.string(), off, what));
  }

 private:
  std::uint32_t raw32(std::size_t off, bool swap) const {
    std::uint32_t u = 0;
    if (off + 4 <= b_.size()) std::memcpy(&u, b_.data() + off, 4);
    return swap ? __builtin_bswap32(u) : u;
  }
  std::filesystem::path file_;
  const std::string& b_;
  std::size_t pos_ = 0;
  bool swap_ = false;
};

struct BinaryHeader {
  std::vector<std::array<int, 3>> dims;
  int ndim = 3;
};

BinaryHeader read_binary_header(RecordReader& r) {
  BinaryHeader h;
  auto [off, len] = r.next();
  int nb = 1;
  if (len == 4) {
    nb = r.int32(off);
    if (nb <= 0) r.fail(off, fmt::format("block count {} must be positive", nb));
    std::tie(off, len) = r.next();
  }
  if (len % (4u * nb) != 0 || (len / (4u * nb) != 2 && len / (4u * nb) != 3))
    r.fail(off, fmt::format("dimension record of {} bytes does not hold 2 or 3 integers per block for {} block(s)",
                            len, nb));
  h.ndim = static_cast<int>(len / (4u * nb));
  for (int b = 0; b < nb; ++b) {
    std::array<int, 3> d{1, 1, 1};
    for (int a = 0; a < h.ndim; ++a) {
      d[a] = r.int32(off + 4u * (b * h.ndim + a));
      if (d[a] <= 0) r.fail(off, fmt::format("block {} dimension {} is {}", b + 1, a + 1, d[a]));
    }
    h.dims.push_back(d);
  }
  return h;
}

Grid read_binary(const std::filesystem::path& file, const std::string& bytes) {
  RecordReader r(file, bytes);
  const BinaryHeader h = read_binary_header(r);
  Grid g;
  for (std::size_t b = 0; b < h.dims.size(); ++b) {
    const auto [ni, nj, nk] = h.dims[b];
    const std::size_t n = static_cast<std::size_t>(ni) * nj * nk;
    const auto [off, len] = r.next();
    const std::size_t vals = static_cast<std::size_t>(h.ndim) * n;
    int bytes_per = 0;
    if (len == vals * 8 || len == vals * 8 + n * 4) bytes_per = 8;
    else if (len == vals * 4 || len == vals * 4 + n * 4) bytes_per = 4;
    else r.fail(off, fmt::format("block {} ({} x {} x {}): coordinate record of {} bytes, expected {} (double) or {} "
                                 "(single)", b + 1, ni, nj, nk, len, vals * 8, vals * 4));
    std::vector<double> c[3];
    for (int a = 0; a < h.ndim; ++a) {
      c[a].resize(n);
      for (std::size_t m = 0; m < n; ++m) c[a][m] = r.real(off + (a * n + m) * bytes_per, bytes_per);
    }
    Block blk;
    if (h.ndim == 2) {
      blk = block_from_2d(ni, nj, std::move(c[0]), std::move(c[1]));
    } else {
      blk.ni = ni;
      blk.nj = nj;
      blk.nk = nk;
      blk.x = std::move(c[0]);
      blk.y = std::move(c[1]);
      blk.z = std::move(c[2]);
    }
    blk.name = fmt::format("block{}", b + 1);
    g.blocks.push_back(std::move(blk));
  }
  if (!r.at_end()) r.fail(0, "extra data after the last block");
  if (h.ndim == 2) add_two_d_patches(g);
  return g;
}

// ---------------------------------------------------------------------------
// Writing.

class RecordWriter {
 public:
  void begin() { mark_ = buf_.size(), put32(0); }
  void end() {
    const auto len = static_cast<std::uint32_t>(buf_.size() - mark_ - 4);
    std::memcpy(buf_.data() + mark_, &len, 4);
    put32(len);
  }
  void put32(std::int64_t v) {
    const auto u = static_cast<std::uint32_t>(v);
    buf_.append(reinterpret_cast<const char*>(&u), 4);
  }
  void put(double v) { buf_.append(reinterpret_cast<const char*>(&v), 8); }
  void put(const std::vector<double>& v) {
    buf_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  }
  void save(const std::filesystem::path& file) const {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(fmt::format("{}: cannot open for writing", file.string()));
    out.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    out.close();
    if (!out) throw IoError(fmt::format("{}: write failed", file.string()));
  }

 private:
  std::string buf_;
  std::size_t mark_ = 0;
};

void write_header(RecordWriter& w, const Grid& grid) {
  static_assert(std::endian::native == std::endian::little, "PLOT3D files are written little-endian");
  w.begin();
  w.put32(static_cast<std::int64_t>(grid.blocks.size()));
  w.end();
  w.begin();
  for (const auto& b : grid.blocks) {
    w.put32(b.ni);
    w.put32(b.nj);
    w.put32(b.nk);
  }
  w.end();
}

}  // namespace

Grid read_plot3d_grid(const std::filesystem::path& file) {
  const std::string bytes = read_all(file);
  Grid g = looks_binary(bytes) ? read_binary(file, bytes) : read_formatted(file, bytes);
  return g;
}

void write_plot3d_grid(const std::filesystem::path& file, const Grid& grid) {
  RecordWriter w;
  write_header(w, grid);
  for (const auto& b : grid.blocks) {
    if (b.x.size() != b.node_count() || b.y.size() != b.node_count() || b.z.size() != b.node_count())
      throw IoError(fmt::format("{}: block '{}' coordinates do not match its size", file.string(), b.name));
    w.begin();
    w.put(b.x);
    w.put(b.y);
    w.put(b.z);
    w.end();
  }
  w.save(file);
}

void write_plot3d_solution(const std::filesystem::path& file, const Grid& grid, const Plot3dSolution& s) {
  if (s.q.size() != grid.blocks.size())
    throw IoError(fmt::format("{}: solution has {} blocks, grid {}", file.string(), s.q.size(), grid.blocks.size()));
  RecordWriter w;
  write_header(w, grid);
  for (std::size_t b = 0; b < grid.blocks.size(); ++b) {
    if (s.q[b].size() != 5 * grid.blocks[b].node_count())
      throw IoError(fmt::format("{}: block {} holds {} values, expected 5 x {} nodes", file.string(), b,
                                s.q[b].size(), grid.blocks[b].node_count()));
    w.begin();
    w.put(s.mach);
    w.put(s.alpha_deg);
    w.put(s.reynolds);
    w.put(s.time);
    w.end();
    w.begin();
    w.put(s.q[b]);
    w.end();
  }
  w.save(file);
}

Plot3dSolution read_plot3d_solution(const std::filesystem::path& file, const Grid& grid) {
  const std::string bytes = read_all(file);
  if (!looks_binary(bytes)) throw IoError(fmt::format("{}: byte 0: expected an unformatted PLOT3D q file", file.string()));
  RecordReader r(file, bytes);
  const BinaryHeader h = read_binary_header(r);
  if (h.dims.size() != grid.blocks.size())
    r.fail(0, fmt::format("{} block(s), the grid has {}", h.dims.size(), grid.blocks.size()));
  Plot3dSolution s;
  for (std::size_t b = 0; b < h.dims.size(); ++b) {
    const Block& gb = grid.blocks[b];
    const int nk = h.ndim == 2 ? gb.nk : h.dims[b][2];
    if (h.dims[b][0] != gb.ni || h.dims[b][1] != gb.nj || nk != gb.nk)
      r.fail(0, fmt::format("block {} is {} x {} x {}, the grid block {} x {} x {}", b + 1, h.dims[b][0],
                            h.dims[b][1], h.dims[b][2], gb.ni, gb.nj, gb.nk));
    auto [off, len] = r.next();
    const int bytes_per = len == 32 ? 8 : len == 16 ? 4 : 0;
    if (bytes_per == 0) r.fail(off, fmt::format("condition record of {} bytes, expected 4 reals", len));
    s.mach = r.real(off, bytes_per);
    s.alpha_deg = r.real(off + bytes_per, bytes_per);
    s.reynolds = r.real(off + 2 * bytes_per, bytes_per);
    s.time = r.real(off + 3 * bytes_per, bytes_per);
    const std::size_t n = gb.node_count();
    std::tie(off, len) = r.next();
    if (len != 5 * n * static_cast<std::size_t>(bytes_per))
      r.fail(off, fmt::format("block {}: q record of {} bytes, expected {}", b + 1, len, 5 * n * bytes_per));
    std::vector<double> q(5 * n);
    for (std::size_t m = 0; m < 5 * n; ++m) q[m] = r.real(off + m * bytes_per, bytes_per);
    s.q.push_back(std::move(q));
  }
  if (!r.at_end()) r.fail(0, "extra data after the last block");
  return s;
}

}  // namespace rotorflow::grid
