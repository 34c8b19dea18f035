#include "rotorflow/core/output.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>

#include <fmt/format.h>

#include "rotorflow/sdk/errors.hpp"

namespace rotorflow {
namespace fs = std::filesystem;

void write_file_atomic(const fs::path& path, const std::string& bytes) {
  // Write a temporary beside the target, fsync it, rename over the target and
  // fsync the folder: a crash leaves either the old file or the new one.
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw IoError("cannot write " + path.string() + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw IoError("cannot write " + path.string() + ": " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    throw IoError("cannot write " + path.string() + ": " + std::strerror(errno));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw IoError("cannot rename " + tmp.string() + " to " + path.string() + ": " + why);
  }
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

CsvWriter::CsvWriter(const fs::path& path, std::size_t columns, std::ios::openmode mode)
    : path_(path), columns_(columns) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  errno = 0;
  out_.open(path, mode);
  if (!out_) throw IoError("cannot write " + path.string() + (errno ? std::string(": ") + std::strerror(errno) : ""));
}

CsvWriter::CsvWriter(const fs::path& path, const std::vector<std::string>& columns)
    : CsvWriter(path, columns.size(), std::ios::out | std::ios::trunc) {
  for (std::size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i];
  out_ << "\n";
}

CsvWriter CsvWriter::resume(const fs::path& path, const std::vector<std::string>& columns, double last_kept) {
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  std::ifstream in(path, std::ios::binary);
  std::string line, kept;
  bool header_seen = false;
  while (in && std::getline(in, line)) {
    if (in.eof()) break;  // a last line without its newline is torn: dropped
    if (!header_seen) {
      if (line != header) return CsvWriter(path, columns);
      header_seen = true;
      kept += line + "\n";
      continue;
    }
    char* end = nullptr;
    const double first = std::strtod(line.c_str(), &end);
    if (end == line.c_str() || first > last_kept) break;
    kept += line + "\n";
  }
  if (!header_seen) return CsvWriter(path, columns);
  write_file_atomic(path, kept);
  return CsvWriter(path, columns.size(), std::ios::out | std::ios::app);
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_)
    throw IoError(fmt::format("{}: row has {} values, header has {}", path_.string(), values.size(), columns_));
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    line += fmt::format("{:.10g}", values[i]);
  }
  errno = 0;
  out_ << line << '\n';
  if (!out_) throw IoError("cannot write " + path_.string() + (errno ? std::string(": ") + std::strerror(errno) : ""));
}

namespace {
std::mutex output_errors_mutex;
std::vector<std::string> output_errors;
}  // namespace

std::vector<std::string> take_output_errors() {
  std::lock_guard<std::mutex> lock(output_errors_mutex);
  std::vector<std::string> out;
  out.swap(output_errors);
  return out;
}

CsvWriter::~CsvWriter() {
  if (!out_.is_open()) return;  // moved from
  errno = 0;
  out_.flush();
  if (!out_) {
    std::lock_guard<std::mutex> lock(output_errors_mutex);
    output_errors.push_back("cannot write " + path_.string() +
                            (errno ? std::string(": ") + std::strerror(errno) : std::string()));
  }
}

void CsvWriter::flush() {
  errno = 0;
  out_.flush();
  if (!out_) throw IoError("cannot write " + path_.string() + (errno ? std::string(": ") + std::strerror(errno) : ""));
}

// ---- OutputFolder -------------------------------------------------------------

namespace {

// Result files a run writes (DESIGN.md §5) that would otherwise stay from an
// earlier run beside this run's outputs. Checkpoints are kept, and so are the
// time series a restart continues.
bool is_stale_result(const fs::path& p, bool restarting) {
  const std::string name = p.filename().string();
  const std::string ext = p.extension().string();
  if (name.rfind("checkpoint", 0) == 0) return false;
  if (restarting && (name == "history.csv" || name == "loads.csv")) return false;
  return name == "summary.json" || name == "grid.xyz" || name == "solution.q" || ext == ".csv" || ext == ".vts" ||
         ext == ".cgns";
}

bool is_leftover_tmp(const fs::path& p) {
  // write_file_atomic's temporaries: NAME.tmp.<pid>
  const std::string name = p.filename().string();
  const auto at = name.rfind(".tmp.");
  if (at == std::string::npos || at + 5 >= name.size()) return false;
  return name.find_first_not_of("0123456789", at + 5) == std::string::npos;
}

}  // namespace

OutputFolder::OutputFolder(const fs::path& dir, bool restarting) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec))
    throw IoError("cannot create output folder " + dir.string() + (ec ? ": " + ec.message() : ": not a folder"));
  const fs::path lock = dir / ".rotorflow.lock";
  // Only a folder that held a run is cleared: `--out` pointed at a folder of
  // the user's own files removes nothing.
  const bool held_a_run = fs::exists(lock, ec) || fs::exists(dir / "summary.json", ec) ||
                          fs::exists(dir / "history.csv", ec) || fs::exists(dir / "checkpoint.bin", ec);
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw IoError("cannot write in output folder " + dir.string() + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char buf[32] = {};
    const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
    std::string holder = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    ::close(fd_);
    fd_ = -1;
    throw ConfigError("--out " + dir.string() + ": the output folder is in use by another run" +
                      (holder.empty() ? "" : " (pid " + holder + ")") +
                      "; wait for it to finish or choose another --out");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size()))
    throw IoError("cannot write " + lock.string() + ": " + std::strerror(errno));
  // We hold the lock: temporaries and results found now belong to earlier runs.
  std::vector<fs::path> remove;
  if (!held_a_run) return;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::error_code ec2;
    if (!e.is_regular_file(ec2)) continue;
    if (is_leftover_tmp(e.path()) || is_stale_result(e.path(), restarting)) remove.push_back(e.path());
  }
  for (const auto& e : fs::directory_iterator(dir / "plots", ec)) {
    std::error_code ec2;
    if (e.is_regular_file(ec2) && e.path().extension() == ".png") remove.push_back(e.path());
  }
  for (const auto& p : remove) fs::remove(p, ec);
}

OutputFolder::~OutputFolder() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace rotorflow
