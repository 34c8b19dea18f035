#include "rotorflow/sdk/input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <iterator>

#include "rotorflow/sdk/errors.hpp"

namespace rotorflow {

namespace {

const char* kind_of(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISFIFO(m)) return "a FIFO (named pipe)";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

}  // namespace

void require_regular_file(const std::filesystem::path& file, const std::string& what, std::uintmax_t max_bytes) {
  // stat, not open: opening a FIFO blocks until a writer appears.
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) {
    const int err = errno;
    throw IoError(file.string() + ": cannot open " + what + ": " +
                  (err == ENOENT ? std::string("no such file") : std::string(std::strerror(err))));
  }
  if (!S_ISREG(st.st_mode))
    throw IoError(file.string() + ": cannot open " + what + ": " + kind_of(st.st_mode) + ", not a regular file");
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    throw IoError(file.string() + ": cannot open " + what + ": " + std::to_string(st.st_size) +
                  " bytes, more than the " + std::to_string(max_bytes) + " bytes accepted");
}

std::ifstream open_input_file(const std::filesystem::path& file, const std::string& what, bool binary) {
  require_regular_file(file, what);
  std::ifstream in(file, binary ? std::ios::in | std::ios::binary : std::ios::in);
  if (!in) throw IoError(file.string() + ": cannot open " + what + ": " + std::strerror(errno));
  return in;
}

std::string read_input_file(const std::filesystem::path& file, const std::string& what, std::uintmax_t max_bytes) {
  require_regular_file(file, what, max_bytes);
  std::ifstream in(file, std::ios::in | std::ios::binary);
  if (!in) throw IoError(file.string() + ": cannot open " + what + ": " + std::strerror(errno));
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace rotorflow
