#include "texgen/synthesis/exemplar/exemplar.hpp"

#include <cmath>
#include <vector>

#include <OpenImageIO/imagebufalgo.h>

#include "texgen/core/error.hpp"
#include "texgen/core/memory_budget.hpp"

namespace texgen::synthesis {
namespace {

std::string size_text(const OIIO::ImageSpec& spec) {
  return std::to_string(spec.width) + "x" + std::to_string(spec.height);
}

/// Reads `path` into a float image, refusing what is not a non-empty 2D image.
OIIO::ImageBuf read_image(const std::filesystem::path& path, const std::string& role) {
  OIIO::ImageBuf image(path.string());
  // spec() reads the header only: refuse a size the machine cannot hold before decoding.
  const OIIO::ImageSpec& header = image.spec();
  core::require_image_memory(role + " '" + path.string() + "'", header.width, header.height,
                             header.depth, header.nchannels);
  if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    std::string why = image.geterror();
    if (why.empty()) why = "not an image OpenImageIO can read";
    throw core::Error(role + " '" + path.string() + "'", why);
  }
  const OIIO::ImageSpec& spec = image.spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    throw core::Error(role + " '" + path.string() + "'", "the image is empty");
  }
  if (spec.depth > 1) {
    throw core::Error(role + " '" + path.string() + "'", "a volume image; give a 2D image");
  }
  return image;
}

/// The first `count` channels of `image`, grey (1 or 2 channels) spread over all of them.
OIIO::ImageBuf channels(const OIIO::ImageBuf& image, int count) {
  const int available = image.spec().nchannels;
  std::vector<int> order(static_cast<size_t>(count));
  for (int c = 0; c < count; ++c) order[static_cast<size_t>(c)] = available >= 3 ? c : 0;
  return OIIO::ImageBufAlgo::channels(image, count, order);
}

void check_same_size(const OIIO::ImageBuf& color, const OIIO::ImageBuf& map,
                     const std::filesystem::path& path, const std::string& role) {
  if (map.spec().width != color.spec().width || map.spec().height != color.spec().height) {
    throw core::Error(role + " '" + path.string() + "'",
                      "it is " + size_text(map.spec()) + " but the colour exemplar is " +
                          size_text(color.spec()) + "; give maps of the same size");
  }
}

}  // namespace

Exemplar make_exemplar(const OIIO::ImageBuf& image, std::string name) {
  if (!image.initialized() || image.spec().width <= 0 || image.spec().height <= 0) {
    throw core::Error("exemplar '" + name + "'", "the image is empty");
  }
  Exemplar exemplar;
  exemplar.name = std::move(name);
  exemplar.color = channels(image, 3);
  return exemplar;
}

Exemplar load_exemplar(const ExemplarFiles& files) {
  Exemplar exemplar =
      make_exemplar(read_image(files.color, "exemplar"), files.color.stem().string());
  if (files.height) {
    const OIIO::ImageBuf height = read_image(*files.height, "height exemplar");
    check_same_size(exemplar.color, height, *files.height, "height exemplar");
    exemplar.height = channels(height, 1);
  }
  if (files.normal) {
    const OIIO::ImageBuf normal = read_image(*files.normal, "normal exemplar");
    check_same_size(exemplar.color, normal, *files.normal, "normal exemplar");
    if (normal.spec().nchannels < 3) {
      throw core::Error("normal exemplar '" + files.normal->string() + "'",
                        "it has " + std::to_string(normal.spec().nchannels) +
                            " channel(s); a normal map needs RGB");
    }
    OIIO::ImageBuf rgb = channels(normal, 3);
    // Decode 2 * rgb - 1 and renormalise (8-bit maps are not exactly unit length).
    OIIO::ImageBuf decoded = OIIO::ImageBufAlgo::mad(rgb, 2.0f, -1.0f);
    const int w = decoded.spec().width, h = decoded.spec().height;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        float n[3];
        decoded.getpixel(x, y, n, 3);
        const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (length > 1e-6f) {
          for (float& v : n) v /= length;
        } else {
          n[0] = n[1] = 0.0f;
          n[2] = 1.0f;
        }
        decoded.setpixel(x, y, n, 3);
      }
    }
    exemplar.normal = std::move(decoded);
  }
  return exemplar;
}

}  // namespace texgen::synthesis
