#include "quality/patch_image.hpp"

#include <algorithm>
#include <cmath>

#include "texgen/core/error.hpp"

namespace texgen::synthesis::detail {

PatchImage make_patch_image(const OIIO::ImageBuf& image, int k, const std::string& role) {
  if (!image.initialized() || image.spec().width <= 0 || image.spec().height <= 0 ||
      image.spec().nchannels <= 0) {
    throw core::Error(role + " image", "the image is empty");
  }
  const OIIO::ImageSpec& spec = image.spec();
  if (spec.width < k || spec.height < k) {
    throw core::Error(role + " image", "it is " + std::to_string(spec.width) + "x" +
                                           std::to_string(spec.height) + ", smaller than the " +
                                           std::to_string(k) + "x" + std::to_string(k) + " patch");
  }
  // Grey (1 or 2 channels): the first channel in R, G and B.
  const int read = spec.nchannels >= 3 ? 3 : 1;
  OIIO::ROI roi = image.roi();
  roi.chbegin = 0;
  roi.chend = read;
  std::vector<float> values(static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height) *
                            static_cast<size_t>(read));
  if (!image.get_pixels(roi, OIIO::TypeDesc::FLOAT, values.data())) {
    throw core::Error(role + " image", "its pixels cannot be read: " + image.geterror());
  }

  PatchImage out;
  out.width = spec.width;
  out.height = spec.height;
  out.k = k;
  out.columns = spec.width - k + 1;
  out.rows = spec.height - k + 1;
  out.pixels.resize(static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height));
  float max_abs = 0.0f;
  for (size_t i = 0; i < out.pixels.size(); ++i) {
    const float* v = &values[i * static_cast<size_t>(read)];
    const float r = v[0], g = v[read == 3 ? 1 : 0], b = v[read == 3 ? 2 : 0];
    if (!std::isfinite(r) || !std::isfinite(g) || !std::isfinite(b)) {
      const size_t w = static_cast<size_t>(spec.width);
      throw core::Error(role + " image", "pixel (" + std::to_string(i % w) + ", " +
                                             std::to_string(i / w) + ") is not finite");
    }
    out.pixels[i] = Float4{r, g, b, 0.0f};
    max_abs = std::max({max_abs, std::fabs(r), std::fabs(g), std::fabs(b)});
  }
  out.max_abs = max_abs;
  return out;
}

}  // namespace texgen::synthesis::detail
