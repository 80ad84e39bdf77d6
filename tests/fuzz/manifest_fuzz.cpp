// Texture-set manifests (core::read_texture_set, what `texgen preview` reads) on arbitrary
// bytes, beside a small valid set of maps named set_basecolor.png, set_height.png,
// set_normal.png and set_displacement.exr, so a manifest that lists them is read through.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "fuzz_support.hpp"
#include "texgen/core/texture_set_reader.hpp"

namespace {

void write_map(const std::string& name, int channels, OIIO::TypeDesc stored) {
  OIIO::ImageBuf image(OIIO::ImageSpec(4, 4, channels, OIIO::TypeDesc::FLOAT));
  const std::vector<float> values{0.2f, 0.5f, 0.8f, 1.0f};
  OIIO::ImageBufAlgo::fill(image, OIIO::cspan<float>(values.data(), channels));
  image.set_write_format(stored);
  if (!image.write((texgen::fuzz::scratch_folder() / name).string())) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  write_map("set_basecolor.png", 3, OIIO::TypeDesc::UINT8);
  write_map("set_height.png", 1, OIIO::TypeDesc::UINT16);
  write_map("set_normal.png", 3, OIIO::TypeDesc::UINT8);
  write_map("set_displacement.exr", 1, OIIO::TypeDesc::FLOAT);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = texgen::fuzz::write_input(data, size, "set.json");
  texgen::fuzz::expect_success_or_error([&] { (void)texgen::core::read_texture_set(path); });
  return 0;
}
