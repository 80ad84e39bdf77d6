#include "texgen/core/scaled_field.hpp"

#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "texgen/core/error.hpp"

namespace texgen::core {
namespace {

/// height = x^2 + y (texture units); colour = position; gradient analytic.
class QuadraticField final : public Field {
 public:
  void evaluate(std::span<const SurfaceSample> samples, std::span<FieldSample> out) const override {
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const glm::dvec3 p = samples[i].position;
      out[i].color = glm::vec3(p);
      out[i].height = static_cast<float>(p.x * p.x + p.y);
      out[i].height_gradient = glm::vec3(static_cast<float>(2.0 * p.x), 1.0f, 0.0f);
      footprints.push_back(samples[i].footprint);
    }
  }
  float height_amplitude() const override { return 4.0f; }
  std::string generator() const override { return "test:quadratic"; }
  nlohmann::json parameters() const override { return {{"k", 1}}; }
  mutable std::vector<float> footprints;
};

TEST(ScaledField, EvaluatesTheInnerFieldInTheScaledFrameAndConvertsHeights) {
  auto inner = std::make_shared<QuadraticField>();
  const ScaledField field(inner, glm::dvec3(1.0, 2.0, 3.0), 4.0);
  SurfaceSample sample;
  sample.position = glm::dvec3(1.5, 2.25, 3.0);  // inner q = (2, 1, 0)
  sample.footprint = 0.125f;
  FieldSample out;
  field.evaluate(std::span<const SurfaceSample>(&sample, 1), std::span<FieldSample>(&out, 1));
  EXPECT_EQ(out.color, glm::vec3(2.0f, 1.0f, 0.0f));
  EXPECT_FLOAT_EQ(out.height, (4.0f + 1.0f) / 4.0f);
  // d(h_inner(s (p - o)) / s) / dp = grad_inner: unchanged.
  EXPECT_EQ(out.height_gradient, glm::vec3(4.0f, 1.0f, 0.0f));
  ASSERT_EQ(inner->footprints.size(), 1u);
  EXPECT_FLOAT_EQ(inner->footprints[0], 0.5f);
  EXPECT_FLOAT_EQ(field.height_amplitude(), 1.0f);
  EXPECT_EQ(field.generator(), "test:quadratic");
  EXPECT_EQ(field.frame()["scale"], 4.0);
  EXPECT_EQ(field.frame()["origin"][1], 2.0);
}

TEST(ScaledField, HandlesMoreSamplesThanOneChunk) {
  auto inner = std::make_shared<QuadraticField>();
  const ScaledField field(inner, glm::dvec3(0.0), 2.0);
  std::vector<SurfaceSample> samples(1000);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    samples[i].position = glm::dvec3(static_cast<double>(i), 0.0, 0.0);
  }
  std::vector<FieldSample> out(samples.size());
  field.evaluate(samples, out);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    ASSERT_EQ(out[i].color.x, static_cast<float>(2.0 * static_cast<double>(i))) << i;
  }
}

TEST(ScaledField, RefusesNonPositiveScales) {
  auto inner = std::make_shared<QuadraticField>();
  EXPECT_THROW(ScaledField(inner, glm::dvec3(0.0), 0.0), Error);
  EXPECT_THROW(ScaledField(inner, glm::dvec3(0.0), -1.0), Error);
  EXPECT_THROW(ScaledField(nullptr, glm::dvec3(0.0), 1.0), Error);
}

}  // namespace
}  // namespace texgen::core
