#pragma once
// Opening the files a case refers to (case file, grids, tables, checkpoints):
// one place that refuses what is not a regular file (a FIFO would block
// forever, /dev/zero never ends, a directory reads as garbage) and bounds the
// size read into memory, each with an IoError naming the file and what it is.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "rotorflow/sdk/export.hpp"

namespace rotorflow {

// Largest input file read into memory whole (1 GiB): the case inputs are
// tables and grids of a few MB; anything beyond is refused, not allocated.
inline constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t(1) << 30;

// Throws IoError "FILE: cannot read WHAT: no such file" / "... is a directory" /
// "... is a FIFO (named pipe), not a regular file" / "... larger than N bytes".
// `what` is e.g. "grid", "C81 table", "checkpoint".
RF_API void require_regular_file(const std::filesystem::path& file, const std::string& what,
                                 std::uintmax_t max_bytes = kMaxInputBytes);

// require_regular_file, then opens it; throws IoError when it cannot be opened.
RF_API std::ifstream open_input_file(const std::filesystem::path& file, const std::string& what,
                                     bool binary = false);

// The whole file, after require_regular_file.
RF_API std::string read_input_file(const std::filesystem::path& file, const std::string& what,
                                   std::uintmax_t max_bytes = kMaxInputBytes);

}  // namespace rotorflow
