#pragma once
/// \file
/// A field placed on an object by a uniform scale and offset, so that a texture designed
/// over the unit tile looks the same on a mesh of any size: the inner field is evaluated at
/// q = (p - origin) * scale. Heights and footprints convert between the two frames
/// (height_object = height_inner / scale); the height gradient is scale-free.

#include <memory>
#include <string>

#include <glm/vec3.hpp>

#include "texgen/core/field.hpp"

namespace texgen::core {

class ScaledField final : public Field {
 public:
  /// `scale` > 0 and finite: texture units per object unit. Throws core::Error otherwise.
  ScaledField(std::shared_ptr<const Field> inner, const glm::dvec3& origin, double scale);

  void evaluate(std::span<const SurfaceSample> samples, std::span<FieldSample> out) const override;
  float height_amplitude() const override;
  bool has_analytic_gradient() const override { return inner_->has_analytic_gradient(); }
  std::string generator() const override { return inner_->generator(); }
  /// The inner field's parameters (the frame is recorded by frame()).
  nlohmann::json parameters() const override { return inner_->parameters(); }

  /// {"origin": [x, y, z], "scale": s}, for manifests (so a renderer can rebuild the field).
  nlohmann::json frame() const;

  const glm::dvec3& origin() const { return origin_; }
  double scale() const { return scale_; }

 private:
  std::shared_ptr<const Field> inner_;
  glm::dvec3 origin_;
  double scale_;
};

}  // namespace texgen::core
