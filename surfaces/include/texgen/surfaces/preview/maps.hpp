#pragma once
/// \file
/// Texture maps prepared for the preview renderer: each map becomes a MIP pyramid (our own
/// 2x2 box filter over float copies of the maps, not OIIO's TextureSystem, so lookups are
/// lock-free, exact and reproducible) sampled trilinearly with wrap-around addressing, the
/// level chosen from the ray-differential footprint in texels.

#include <memory>

#include <OpenImageIO/imagebuf.h>

#include "texgen/core/texture_set.hpp"

namespace texgen::surfaces {

namespace render_detail {
class MipPyramid;
}

/// The basecolor, height and normal maps of a texture set as MIP pyramids.
class PreviewMaps {
 public:
  /// Copies and filters the maps of `set` (they must be initialised, of equal size, with 3,
  /// 1 and 3 channels; throws core::Error otherwise).
  explicit PreviewMaps(const core::TextureSet& set);
  ~PreviewMaps();
  PreviewMaps(PreviewMaps&&) noexcept;
  PreviewMaps& operator=(PreviewMaps&&) noexcept;

  int width() const;   ///< texels at level 0
  int height() const;  ///< texels at level 0
  const render_detail::MipPyramid& basecolor() const { return *basecolor_; }
  const render_detail::MipPyramid& height_map() const { return *height_; }  ///< object units
  const render_detail::MipPyramid& normal_map() const { return *normal_; }

 private:
  std::unique_ptr<render_detail::MipPyramid> basecolor_;
  std::unique_ptr<render_detail::MipPyramid> height_;
  std::unique_ptr<render_detail::MipPyramid> normal_;
};

/// A lat-long environment map (linear RGB; u = longitude from -z towards +x, v up) seen in
/// mirror directions and as the background. Sampled bilinearly at level 0.
class PreviewEnvironment {
 public:
  /// `latlong` must have 3 or more channels (the first 3 are used). Throws core::Error.
  explicit PreviewEnvironment(const OIIO::ImageBuf& latlong);
  ~PreviewEnvironment();
  PreviewEnvironment(PreviewEnvironment&&) noexcept;
  PreviewEnvironment& operator=(PreviewEnvironment&&) noexcept;

  const render_detail::MipPyramid& image() const { return *image_; }

 private:
  std::unique_ptr<render_detail::MipPyramid> image_;
};

}  // namespace texgen::surfaces
