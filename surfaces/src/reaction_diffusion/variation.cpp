// Parameters varying over the domain: parsing, the sources' per-cell values, the per-cell
// reactions and their extremes.

#include "texgen/surfaces/reaction_diffusion/variation.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <OpenImageIO/imagebuf.h>

#include "texgen/core/error.hpp"
#include "texgen/core/memory_budget.hpp"
#include "texgen/surfaces/reaction_diffusion/system.hpp"

namespace texgen::surfaces::rd {
namespace {

/// The Reaction member a parameter name sets (nullptr for second_rate and unknown names).
double Reaction::*member(const std::string& name) {
  if (name == "rate") return &Reaction::rate;
  if (name == "beta") return &Reaction::beta;
  if (name == "beta_jitter") return &Reaction::beta_jitter;
  if (name == "diffusion_a") return &Reaction::diffusion_a;
  if (name == "diffusion_b") return &Reaction::diffusion_b;
  if (name == "kappa") return &Reaction::kappa;
  if (name == "sigma") return &Reaction::sigma;
  if (name == "nu") return &Reaction::nu;
  if (name == "feed") return &Reaction::feed;
  if (name == "kill") return &Reaction::kill;
  return nullptr;
}

/// The member a variation sets in a stage, or nullptr when it does not apply there.
double Reaction::*stage_member(const std::string& name, bool second_stage) {
  if (name == "second_rate") return second_stage ? &Reaction::rate : nullptr;
  if (name == "rate" && second_stage) return nullptr;
  return member(name);
}

core::Error bad(const std::string& name, const std::string& why) {
  return core::Error("rd parameter \"" + name + "\"",
                     why +
                         "; a varying value is {\"from\": \"height\"|\"curvature\"|\"map\", "
                         "\"low\": L, \"high\": H, \"axis\": \"x\"|\"y\"|\"z\", \"file\": "
                         "IMAGE} or \"L..H@height[:axis]\", \"L..H@curvature\", "
                         "\"L..H@map:IMAGE\"");
}

int axis_of(const std::string& name, const std::string& text) {
  if (text == "x") return 0;
  if (text == "y") return 1;
  if (text == "z") return 2;
  throw bad(name, "axis \"" + text + "\" is not x, y or z");
}

double number_of(const std::string& name, const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(value)) {
    throw bad(name, "\"" + text + "\" is not a number");
  }
  return value;
}

/// Grey in [0, 1] by bilinear interpolation at (u, v) (v up, 0 at the bottom), wrapping.
class GreyMap {
 public:
  explicit GreyMap(const std::string& file) {
    OIIO::ImageBuf image(file);
    if (!image.init_spec(file, 0, 0)) {
      throw core::Error("rd map " + file, "cannot be read as an image (" + image.geterror() + ")");
    }
    const OIIO::ImageSpec& spec = image.spec();
    core::require_image_memory("rd map " + file, spec.width, spec.height, spec.depth,
                               spec.nchannels);
    if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
      throw core::Error("rd map " + file, "cannot be decoded (" + image.geterror() + ")");
    }
    width_ = spec.width;
    height_ = spec.height;
    // One bulk copy instead of a getpixel() call per texel; grey = the mean of the colour
    // channels (the first channel of a grey or grey + alpha image).
    const auto texels = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    const auto stride = static_cast<std::size_t>(spec.nchannels);
    std::vector<float> pixels(texels * stride);
    if (!image.get_pixels(image.roi(), OIIO::TypeDesc::FLOAT, pixels.data())) {
      throw core::Error("rd map " + file, "cannot be decoded (" + image.geterror() + ")");
    }
    const std::size_t channels = stride >= 3 ? 3 : 1;
    grey_.resize(texels);
    for (std::size_t t = 0; t < texels; ++t) {
      double sum = 0.0;
      for (std::size_t c = 0; c < channels; ++c) sum += static_cast<double>(pixels[t * stride + c]);
      grey_[t] = std::clamp(sum / static_cast<double>(channels), 0.0, 1.0);
    }
  }
  /// `wrap`: the image repeats (a tile); else texels beyond its edges are its edge texels.
  double at(double u, double v, bool wrap) const {
    const double x = u * static_cast<double>(width_) - 0.5;
    const double y = (1.0 - v) * static_cast<double>(height_) - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const double wx = x - fx, wy = y - fy;
    auto texel = [&](double i, double j) {
      long xi = static_cast<long>(i), yj = static_cast<long>(j);
      if (wrap) {
        xi = ((xi % width_) + width_) % width_;
        yj = ((yj % height_) + height_) % height_;
      } else {
        xi = std::clamp(xi, 0L, width_ - 1);
        yj = std::clamp(yj, 0L, height_ - 1);
      }
      return grey_[static_cast<std::size_t>(yj * width_ + xi)];
    };
    return (1 - wy) * ((1 - wx) * texel(fx, fy) + wx * texel(fx + 1, fy)) +
           wy * ((1 - wx) * texel(fx, fy + 1) + wx * texel(fx + 1, fy + 1));
  }

 private:
  long width_ = 0, height_ = 0;
  std::vector<double> grey_;
};

/// `values` mapped linearly from [lo, hi] onto [0, 1], clamped (all 0.5 when lo = hi).
std::vector<double> rescaled(std::vector<double> values, double lo, double hi) {
  for (double& v : values) v = hi > lo ? std::clamp((v - lo) / (hi - lo), 0.0, 1.0) : 0.5;
  return values;
}

}  // namespace

bool may_vary(const std::string& name) {
  return name == "second_rate" || member(name) != nullptr;
}

double reaction_parameter(const Reaction& reaction, const std::string& name) {
  double Reaction::*field = name == "second_rate" ? &Reaction::rate : member(name);
  return field == nullptr ? 0.0 : reaction.*field;
}

bool parse_variation(const std::string& name, const nlohmann::json& value,
                     ParameterVariation& out) {
  out = ParameterVariation{};
  out.parameter = name;
  std::string from;
  if (value.is_object()) {
    for (const auto& [key, v] : value.items()) {
      if (key != "from" && key != "low" && key != "high" && key != "axis" && key != "file") {
        throw bad(name, "unknown key \"" + key + "\"");
      }
    }
    if (!value.contains("from") || !value["from"].is_string())
      throw bad(name, "\"from\" is missing");
    if (!value.contains("low") || !value["low"].is_number() || !value.contains("high") ||
        !value["high"].is_number()) {
      throw bad(name, "\"low\" and \"high\" must be numbers");
    }
    from = value["from"].get<std::string>();
    out.low = value["low"].get<double>();
    out.high = value["high"].get<double>();
    if (value.contains("axis")) {
      if (!value["axis"].is_string()) throw bad(name, "\"axis\" must be \"x\", \"y\" or \"z\"");
      out.axis = axis_of(name, value["axis"].get<std::string>());
    } else if (from == "map") {
      out.axis = 2;
    }
    if (value.contains("file")) {
      if (!value["file"].is_string()) throw bad(name, "\"file\" must be a path");
      out.file = value["file"].get<std::string>();
    }
  } else if (value.is_string()) {
    const std::string text = value.get<std::string>();
    const std::size_t dots = text.find(".."), at = text.find('@');
    if (dots == std::string::npos || at == std::string::npos || at < dots) {
      throw bad(name, "\"" + text + "\" is not a number nor a varying value");
    }
    out.low = number_of(name, text.substr(0, dots));
    out.high = number_of(name, text.substr(dots + 2, at - dots - 2));
    std::string rest = text.substr(at + 1);
    const std::size_t colon = rest.find(':');
    from = rest.substr(0, colon);
    const std::string argument = colon == std::string::npos ? "" : rest.substr(colon + 1);
    if (from == "height" && !argument.empty()) out.axis = axis_of(name, argument);
    if (from == "map") out.file = argument, out.axis = 2;
    if (from == "curvature" && !argument.empty()) throw bad(name, "curvature takes no argument");
  } else {
    return false;
  }
  if (from == "height") {
    out.source = VariationSource::height;
  } else if (from == "curvature") {
    out.source = VariationSource::curvature;
  } else if (from == "map") {
    out.source = VariationSource::map;
    if (out.file.empty()) throw bad(name, "a map needs its image file");
    std::error_code error;
    if (!std::filesystem::is_regular_file(out.file, error)) {
      throw core::Error("rd parameter \"" + name + "\" map " + out.file,
                        "no such file; give the path of a greyscale image");
    }
  } else {
    throw bad(name, "unknown source \"" + from + "\"");
  }
  if (!may_vary(name)) {
    throw core::Error("rd parameter \"" + name + "\"",
                      "cannot vary over the domain; the reaction's parameters can (rate, beta, "
                      "beta_jitter, diffusion_a, diffusion_b, kappa, sigma, nu, feed, kill, "
                      "second_rate)");
  }
  return true;
}

nlohmann::json ParameterVariation::to_json() const {
  static const char* const axes[] = {"x", "y", "z"};
  nlohmann::json j = {{"from", source == VariationSource::height      ? "height"
                               : source == VariationSource::curvature ? "curvature"
                                                                      : "map"},
                      {"low", low},
                      {"high", high}};
  if (source != VariationSource::curvature) j["axis"] = axes[axis];
  if (source == VariationSource::map) j["file"] = file;
  return j;
}

std::vector<double> variation_weights(const ParameterVariation& variation,
                                      const VariationDomain& domain) {
  const std::vector<Eigen::Vector3d>& positions = *domain.positions;
  const std::size_t n = positions.size();
  switch (variation.source) {
    case VariationSource::height: {
      std::vector<double> h(n);
      for (std::size_t i = 0; i < n; ++i) h[i] = positions[i][variation.axis];
      const auto [lo, hi] = std::minmax_element(h.begin(), h.end());
      return rescaled(h, n ? *lo : 0.0, n ? *hi : 0.0);
    }
    case VariationSource::curvature: {
      if (domain.mean_curvature.size() != n) {
        throw core::Error("rd parameter \"" + variation.parameter + "\"",
                          "varies with curvature, which only a mesh has; give --mesh, or vary "
                          "it with height or a map");
      }
      std::vector<double> sorted = domain.mean_curvature;
      std::sort(sorted.begin(), sorted.end());
      const double lo = sorted[static_cast<std::size_t>(0.05 * static_cast<double>(n - 1))];
      const double hi = sorted[static_cast<std::size_t>(0.95 * static_cast<double>(n - 1))];
      return rescaled(domain.mean_curvature, lo, hi);
    }
    case VariationSource::map: {
      const GreyMap map(variation.file);
      std::vector<double> w(n);
      if (domain.tile > 0.0) {
        for (std::size_t i = 0; i < n; ++i) {
          w[i] = map.at(positions[i].x() / domain.tile, positions[i].y() / domain.tile, true);
        }
        return w;
      }
      // Projected along the axis: the other two, in right-handed order, span the box.
      const int u_axis = (variation.axis + 1) % 3, v_axis = (variation.axis + 2) % 3;
      Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
      for (const auto& p : positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      const Eigen::Vector3d size = (hi - lo).cwiseMax(1e-12);
      for (std::size_t i = 0; i < n; ++i) {
        const double u = (positions[i][u_axis] - lo[u_axis]) / size[u_axis];
        const double v = (positions[i][v_axis] - lo[v_axis]) / size[v_axis];
        w[i] = map.at(u, v, false);  // the projection does not wrap
      }
      return w;
    }
  }
  return std::vector<double>(n, 0.0);
}

std::vector<Reaction> cell_reactions(const Reaction& base,
                                     const std::vector<ParameterVariation>& variations,
                                     const VariationDomain& domain, bool second_stage) {
  std::vector<Reaction> cells;
  for (const ParameterVariation& variation : variations) {
    double Reaction::*field = stage_member(variation.parameter, second_stage);
    if (field == nullptr) continue;
    if (cells.empty()) cells.assign(domain.positions->size(), base);
    const std::vector<double> w = variation_weights(variation, domain);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      cells[i].*field = variation.low + (variation.high - variation.low) * w[i];
    }
  }
  return cells;
}

std::vector<Reaction> extreme_reactions(const Reaction& base,
                                        const std::vector<ParameterVariation>& variations,
                                        bool second_stage) {
  std::vector<Reaction> corners{base};
  for (const ParameterVariation& variation : variations) {
    double Reaction::*field = stage_member(variation.parameter, second_stage);
    if (field == nullptr) continue;
    std::vector<Reaction> next;
    for (const Reaction& r : corners) {
      for (const double value : {variation.low, variation.high}) {
        next.push_back(r);
        next.back().*field = value;
      }
    }
    corners = std::move(next);
  }
  return corners;
}

}  // namespace texgen::surfaces::rd
