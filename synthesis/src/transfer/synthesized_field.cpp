#include <cmath>

#include "texgen/synthesis/transfer/synthesized_maps.hpp"
#include "transfer/map_sampler.hpp"

namespace texgen::synthesis {
namespace {

class SynthesizedField final : public core::Field {
 public:
  SynthesizedField(SynthesizedMaps maps, MapPlacement placement, nlohmann::json parameters)
      : sampler_(maps, placement, detail::MapEdges::wrap), parameters_(std::move(parameters)) {}

  void evaluate(std::span<const core::SurfaceSample> samples,
                std::span<core::FieldSample> out) const override {
    for (std::size_t s = 0; s < samples.size(); ++s) {
      double fx = static_cast<double>(samples[s].uv.x) * sampler_.width() - 0.5;
      double fy = (1.0 - static_cast<double>(samples[s].uv.y)) * sampler_.height() - 0.5;
      // Texel centres (up to float rounding of uv) return the texel itself.
      if (std::abs(fx - std::round(fx)) < 1e-3) fx = std::round(fx);
      if (std::abs(fy - std::round(fy)) < 1e-3) fy = std::round(fy);
      const detail::MapValue v = sampler_.at(fx, fy);
      core::FieldSample& o = out[s];
      o.color = v.color;
      o.height = v.height;
      o.height_gradient = v.slope.x * samples[s].tangent + v.slope.y * samples[s].bitangent;
    }
  }

  float height_amplitude() const override { return sampler_.amplitude(); }
  std::string generator() const override { return "synthesis"; }
  nlohmann::json parameters() const override { return parameters_; }

 private:
  detail::MapSampler sampler_;
  nlohmann::json parameters_;
};

}  // namespace

std::unique_ptr<core::Field> make_synthesized_field(SynthesizedMaps maps, MapPlacement placement,
                                                    nlohmann::json parameters) {
  return std::make_unique<SynthesizedField>(std::move(maps), placement, std::move(parameters));
}

}  // namespace texgen::synthesis
