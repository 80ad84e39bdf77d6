// Environment map files as `texgen preview --env` reads them (surfaces::load_environment: the
// header's memory check, the decode to linear RGB), then the renderer's lat-long map built
// from what was read. OpenImageIO's decoders are not ours and not instrumented, as in
// image_fuzz.cpp; TEXGEN_FUZZ_EXTENSION (".png", ".exr") names the scratch file.

#include <cstddef>
#include <cstdint>

#include <OpenImageIO/imagecache.h>

#include "fuzz_support.hpp"
#include "texgen/surfaces/preview/environment_file.hpp"
#include "texgen/surfaces/preview/maps.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = texgen::fuzz::write_input(data, size, "environment" TEXGEN_FUZZ_EXTENSION);
  texgen::fuzz::expect_success_or_error([&] {
    const texgen::surfaces::PreviewEnvironment environment(
        texgen::surfaces::load_environment(path.string()));
  });
  // ImageBuf(path) goes through OIIO's shared cache: forget this file, or the next input
  // (same name, other bytes) would be served from it.
  OIIO::ImageCache::create(true)->invalidate(OIIO::ustring(path.string()));
  return 0;
}
