// PLOT3D grids (formatted and unformatted, detected from the bytes).
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "rotorflow/grid/plot3d.hpp"
#include "rotorflow/sdk/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = rotorflow::fuzz::input_file(data, size, ".xyz");
  try {
    (void)rotorflow::grid::read_plot3d_grid(file);
  } catch (const rotorflow::Error&) {
  }
  return 0;
}
