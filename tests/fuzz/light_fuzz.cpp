// Preview light files (surfaces::load_light_rig) on arbitrary bytes.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "texgen/surfaces/preview/lights.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = texgen::fuzz::write_input(data, size, "lights.json");
  texgen::fuzz::expect_success_or_error([&] { (void)texgen::surfaces::load_light_rig(path); });
  return 0;
}
