#pragma once
// The readers take paths: each input is written to a file of this process.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace rotorflow::fuzz {

inline std::filesystem::path input_file(const std::uint8_t* data, std::size_t size, const std::string& ext) {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("rotorflow_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  const auto f = dir / ("input" + ext);
  std::ofstream(f, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                            static_cast<std::streamsize>(size));
  return f;
}

}  // namespace rotorflow::fuzz
