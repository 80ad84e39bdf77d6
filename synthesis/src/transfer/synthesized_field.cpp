#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "texgen/synthesis/transfer/synthesized_maps.hpp"

namespace texgen::synthesis {
namespace {

float srgb_to_linear(float encoded) {
  const double v = encoded;
  return static_cast<float>(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
}

std::vector<float> pixels_of(const OIIO::ImageBuf& image) {
  std::vector<float> out(static_cast<std::size_t>(image.spec().width) * image.spec().height *
                         image.spec().nchannels);
  image.get_pixels(image.roi(), OIIO::TypeDesc::FLOAT, out.data());
  return out;
}

int wrap(int v, int n) {
  v %= n;
  return v < 0 ? v + n : v;
}

/// Bilinear lookup position: the four texels and their weights.
struct Bilinear {
  std::size_t i00, i10, i01, i11;
  float fx, fy;
};

class SynthesizedField final : public core::Field {
 public:
  SynthesizedField(SynthesizedMaps maps, MapPlacement placement, nlohmann::json parameters)
      : width_(maps.color.spec().width),
        height_(maps.color.spec().height),
        placement_(placement),
        parameters_(std::move(parameters)) {
    color_ = pixels_of(maps.color);
    for (float& v : color_) v = srgb_to_linear(v);
    const std::vector<float> h = pixels_of(maps.height);
    const float scale = static_cast<float>(2.0 * placement.relief * placement.texel_size);
    height_map_.resize(h.size());
    for (std::size_t i = 0; i < h.size(); ++i) height_map_[i] = (h[i] - 0.5f) * scale;
    // Slopes (object units per object unit) along +x (right) and +y (up, OpenGL).
    slope_.resize(2 * h.size());
    if (maps.normal.initialized()) {
      const std::vector<float> n = pixels_of(maps.normal);
      for (std::size_t i = 0; i < h.size(); ++i) {
        const float nz = std::max(n[3 * i + 2], 0.05f);
        slope_[2 * i] = -n[3 * i] / nz;
        slope_[2 * i + 1] = -n[3 * i + 1] / nz;
      }
    } else {
      const float per_texel = static_cast<float>(1.0 / placement.texel_size);
      for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
          const auto at = [&](int xx, int yy) {
            return height_map_[static_cast<std::size_t>(wrap(yy, height_)) * width_ +
                               wrap(xx, width_)];
          };
          const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
          slope_[2 * i] = 0.5f * (at(x + 1, y) - at(x - 1, y)) * per_texel;
          slope_[2 * i + 1] = 0.5f * (at(x, y - 1) - at(x, y + 1)) * per_texel;  // rows go down
        }
    }
    amplitude_ = static_cast<float>(placement.relief * placement.texel_size);
  }

  void evaluate(std::span<const core::SurfaceSample> samples,
                std::span<core::FieldSample> out) const override {
    for (std::size_t s = 0; s < samples.size(); ++s) {
      const Bilinear b = locate(samples[s].uv);
      const auto mix = [&](const std::vector<float>& data, int channels, int c) {
        const float a =
            data[b.i00 * channels + c] * (1.0f - b.fx) + data[b.i10 * channels + c] * b.fx;
        const float d =
            data[b.i01 * channels + c] * (1.0f - b.fx) + data[b.i11 * channels + c] * b.fx;
        return a * (1.0f - b.fy) + d * b.fy;
      };
      core::FieldSample& o = out[s];
      o.color = {mix(color_, 3, 0), mix(color_, 3, 1), mix(color_, 3, 2)};
      o.height = mix(height_map_, 1, 0);
      o.height_gradient =
          mix(slope_, 2, 0) * samples[s].tangent + mix(slope_, 2, 1) * samples[s].bitangent;
    }
  }

  float height_amplitude() const override { return amplitude_; }
  std::string generator() const override { return "synthesis"; }
  nlohmann::json parameters() const override { return parameters_; }

 private:
  Bilinear locate(glm::vec2 uv) const {
    double fx = static_cast<double>(uv.x) * width_ - 0.5;
    double fy = (1.0 - static_cast<double>(uv.y)) * height_ - 0.5;
    // Texel centres (up to float rounding of uv) return the texel itself.
    if (std::abs(fx - std::round(fx)) < 1e-3) fx = std::round(fx);
    if (std::abs(fy - std::round(fy)) < 1e-3) fy = std::round(fy);
    const double x0 = std::floor(fx), y0 = std::floor(fy);
    const int ix = static_cast<int>(x0), iy = static_cast<int>(y0);
    const auto index = [&](int x, int y) {
      return static_cast<std::size_t>(wrap(y, height_)) * width_ + wrap(x, width_);
    };
    return {index(ix, iy),         index(ix + 1, iy),           index(ix, iy + 1),
            index(ix + 1, iy + 1), static_cast<float>(fx - x0), static_cast<float>(fy - y0)};
  }

  int width_, height_;
  MapPlacement placement_;
  nlohmann::json parameters_;
  std::vector<float> color_, height_map_, slope_;
  float amplitude_ = 0.0f;
};

}  // namespace

std::unique_ptr<core::Field> make_synthesized_field(SynthesizedMaps maps, MapPlacement placement,
                                                    nlohmann::json parameters) {
  return std::make_unique<SynthesizedField>(std::move(maps), placement, std::move(parameters));
}

}  // namespace texgen::synthesis
