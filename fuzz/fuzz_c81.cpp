// C81 airfoil tables.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "rotorflow/liftingline/c81_table.hpp"
#include "rotorflow/sdk/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = rotorflow::fuzz::input_file(data, size, ".c81");
  try {
    (void)rotorflow::liftingline::read_c81(file);
  } catch (const rotorflow::Error&) {
  }
  return 0;
}
