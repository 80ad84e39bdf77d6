// PreviewMaps / PreviewEnvironment: a texture set's maps and an environment as MIP pyramids.

#include "texgen/surfaces/preview/maps.hpp"
#include "preview/mip.hpp"
#include "texgen/core/error.hpp"

namespace texgen::surfaces {

namespace {

void require_map(const OIIO::ImageBuf& map, const char* which, int channels,
                 const OIIO::ROI& size) {
  const std::string what = std::string("texture set ") + which + " map";
  if (!map.initialized()) throw core::Error(what, "is empty");
  if (map.nchannels() != channels) {
    throw core::Error(what, "has " + std::to_string(map.nchannels()) + " channels, expected " +
                                std::to_string(channels));
  }
  if (map.roi().width() != size.width() || map.roi().height() != size.height()) {
    throw core::Error(what, "differs in size from the basecolor map");
  }
}

}  // namespace

PreviewMaps::PreviewMaps(const core::TextureSet& set) {
  if (!set.basecolor.initialized()) throw core::Error("texture set basecolor map", "is empty");
  const OIIO::ROI size = set.basecolor.roi();
  require_map(set.basecolor, "basecolor", 3, size);
  require_map(set.height, "height", 1, size);
  require_map(set.normal, "normal", 3, size);
  basecolor_ = std::make_unique<render_detail::MipPyramid>(set.basecolor, 3);
  height_ = std::make_unique<render_detail::MipPyramid>(set.height, 1);
  normal_ = std::make_unique<render_detail::MipPyramid>(set.normal, 3);
}

PreviewMaps::~PreviewMaps() = default;
PreviewMaps::PreviewMaps(PreviewMaps&&) noexcept = default;
PreviewMaps& PreviewMaps::operator=(PreviewMaps&&) noexcept = default;
int PreviewMaps::width() const {
  return basecolor_->width();
}
int PreviewMaps::height() const {
  return basecolor_->height();
}

PreviewEnvironment::PreviewEnvironment(const OIIO::ImageBuf& latlong) {
  if (!latlong.initialized() || latlong.nchannels() < 3) {
    throw core::Error("environment map", "needs an RGB image (3 or more channels)");
  }
  image_ = std::make_unique<render_detail::MipPyramid>(latlong, 3);
}

PreviewEnvironment::~PreviewEnvironment() = default;
PreviewEnvironment::PreviewEnvironment(PreviewEnvironment&&) noexcept = default;
PreviewEnvironment& PreviewEnvironment::operator=(PreviewEnvironment&&) noexcept = default;

}  // namespace texgen::surfaces
