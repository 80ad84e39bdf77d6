#include "texgen/core/scaled_field.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "texgen/core/error.hpp"

namespace texgen::core {

ScaledField::ScaledField(std::shared_ptr<const Field> inner, const glm::dvec3& origin, double scale)
    : inner_(std::move(inner)), origin_(origin), scale_(scale) {
  if (!inner_) {
    throw Error("scaled field", "no inner field");
  }
  if (!std::isfinite(scale) || scale <= 0.0) {
    throw Error("scaled field",
                "scale must be a finite number > 0 (texture units per object "
                "unit), got " +
                    std::to_string(scale));
  }
}

void ScaledField::evaluate(std::span<const SurfaceSample> samples,
                           std::span<FieldSample> out) const {
  constexpr std::size_t kChunk = 256;
  std::vector<SurfaceSample> moved(std::min(kChunk, samples.size()));
  const float inverse = static_cast<float>(1.0 / scale_);
  for (std::size_t start = 0; start < samples.size(); start += kChunk) {
    const std::size_t n = std::min(kChunk, samples.size() - start);
    for (std::size_t i = 0; i < n; ++i) {
      moved[i] = samples[start + i];
      moved[i].position = (moved[i].position - origin_) * scale_;
      moved[i].footprint = static_cast<float>(static_cast<double>(moved[i].footprint) * scale_);
    }
    const std::span<FieldSample> chunk = out.subspan(start, n);
    inner_->evaluate(std::span<const SurfaceSample>(moved.data(), n), chunk);
    for (FieldSample& s : chunk) s.height *= inverse;
  }
}

float ScaledField::height_amplitude() const {
  return static_cast<float>(static_cast<double>(inner_->height_amplitude()) / scale_);
}

nlohmann::json ScaledField::frame() const {
  return {{"origin", {origin_.x, origin_.y, origin_.z}}, {"scale", scale_}};
}

}  // namespace texgen::core
