#pragma once
/// \file
/// A field answers "what is here?" for surface samples. Every generator (solid noise,
/// reaction-diffusion, synthesis) implements it; every domain (2D tile, mesh atlas, preview
/// camera) evaluates it.

#include <span>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace texgen::core {

/// One point of a surface where a field is evaluated.
struct SurfaceSample {
  glm::dvec3 position{0.0};               ///< object space, object units
  glm::vec3 normal{0.0f, 0.0f, 1.0f};     ///< unit surface normal
  glm::vec3 tangent{1.0f, 0.0f, 0.0f};    ///< unit, along +u
  glm::vec3 bitangent{0.0f, 1.0f, 0.0f};  ///< unit, along +v (OpenGL convention)
  glm::vec2 uv{0.0f};                     ///< texture coordinates, origin bottom-left
  float footprint = 0.0f;                 ///< filter width in object units (0 = point sample)
};

/// What a field says about one sample.
struct FieldSample {
  glm::vec3 color{0.0f};  ///< linear RGB, each in [0,1]
  float height = 0.0f;    ///< object units along the normal, |height| <= height_amplitude()
  /// Object-space gradient of `height` (object units per object unit). Meaningful only when
  /// the field has_analytic_gradient().
  glm::vec3 height_gradient{0.0f};
};

/// A colour + height function over surface samples. Implementations are immutable after
/// construction, thread-safe, and deterministic (same sample → same bits).
class Field {
 public:
  virtual ~Field() = default;

  /// Evaluates `samples[i]` into `out[i]`; both spans have the same size.
  virtual void evaluate(std::span<const SurfaceSample> samples,
                        std::span<FieldSample> out) const = 0;

  /// Upper bound of |height| in object units: the height map maps [-a, a] to [0, 1].
  /// Declared, not measured, so any crop of a map equals the same crop of the whole map.
  virtual float height_amplitude() const = 0;

  /// True when FieldSample::height_gradient is filled analytically.
  virtual bool has_analytic_gradient() const { return true; }

  /// Generator name for the manifest, e.g. "solid:marble".
  virtual std::string generator() const = 0;

  /// Every parameter (including seed) as JSON, for the manifest.
  virtual nlohmann::json parameters() const = 0;
};

}  // namespace texgen::core
