#pragma once
// Helpers for the core tests: analytic test fields and a self-removing temporary folder.

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "texgen/core/field.hpp"

namespace texgen::core::testing {

/// height = A sin(kx) cos(ky) with k = 2π / wavelength; colour varies with x and y.
class WaveField : public Field {
 public:
  explicit WaveField(double amplitude = 0.25, double wavelength = 1.0, bool analytic = true)
      : amplitude_(amplitude), k_(2.0 * std::numbers::pi / wavelength), analytic_(analytic) {}

  static double height_at(double amplitude, double k, double x, double y) {
    return amplitude * std::sin(k * x) * std::cos(k * y);
  }
  /// Object-space gradient of height_at.
  static glm::dvec3 gradient_at(double amplitude, double k, double x, double y) {
    return {amplitude * k * std::cos(k * x) * std::cos(k * y),
            -amplitude * k * std::sin(k * x) * std::sin(k * y), 0.0};
  }

  void evaluate(std::span<const SurfaceSample> samples, std::span<FieldSample> out) const override {
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const glm::dvec3 p = samples[i].position;
      out[i].height = static_cast<float>(height_at(amplitude_, k_, p.x, p.y));
      out[i].height_gradient =
          analytic_ ? glm::vec3(gradient_at(amplitude_, k_, p.x, p.y)) : glm::vec3(0.0f);
      out[i].color = glm::vec3(static_cast<float>(0.5 + 0.5 * std::sin(3.0 * p.x)),
                               static_cast<float>(0.5 + 0.5 * std::cos(5.0 * p.y)), 0.25f);
    }
  }
  float height_amplitude() const override { return static_cast<float>(amplitude_); }
  bool has_analytic_gradient() const override { return analytic_; }
  std::string generator() const override { return "test:wave"; }
  nlohmann::json parameters() const override {
    return {{"amplitude", amplitude_}, {"k", k_}, {"analytic", analytic_}};
  }

  double amplitude() const { return amplitude_; }
  double k() const { return k_; }

 private:
  double amplitude_;
  double k_;
  bool analytic_;
};

/// A fresh folder under the system temporary directory, removed with its contents.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    static std::atomic<int> counter{0};
    path_ =
        std::filesystem::temp_directory_path() / ("texgen_core_test_" + std::to_string(getpid()) +
                                                  "_" + std::to_string(counter.fetch_add(1)));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

  /// Names of everything (files and folders, hidden ones included) under the folder.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(path_)) {
      names.push_back(std::filesystem::relative(entry.path(), path_).string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace texgen::core::testing
