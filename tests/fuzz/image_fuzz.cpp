// Image files as synthesis reads its exemplars (synthesis::load_exemplar: our header and
// memory checks before decoding, then the channel handling), on arbitrary bytes given as
// both the colour and the height exemplar. OpenImageIO's decoders are not ours and not
// instrumented; what this harness checks is the wrapper around them. TEXGEN_FUZZ_EXTENSION
// (".png", ".exr") names the scratch file, which is where OpenImageIO starts guessing.

#include <cstddef>
#include <cstdint>

#include <OpenImageIO/imagecache.h>

#include "fuzz_support.hpp"
#include "texgen/synthesis/exemplar/exemplar.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = texgen::fuzz::write_input(data, size, "exemplar" TEXGEN_FUZZ_EXTENSION);
  texgen::fuzz::expect_success_or_error([&] {
    (void)texgen::synthesis::load_exemplar({path, path, {}});
  });
  // ImageBuf(path) goes through OIIO's shared cache: forget this file, or the next input
  // (same name, other bytes) would be served from it.
  OIIO::ImageCache::create(true)->invalidate(OIIO::ustring(path.string()));
  return 0;
}
