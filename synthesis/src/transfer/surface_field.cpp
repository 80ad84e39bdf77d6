#include "texgen/synthesis/transfer/surface_field.hpp"

#include <glm/geometric.hpp>

#include "texgen/surfaces/closest_point/surface_locator.hpp"
#include "texgen/synthesis/transfer/synthesized_maps.hpp"
#include "transfer/map_sampler.hpp"

namespace texgen::synthesis {
namespace {

/// The exemplar's own maps, decoded as synthesised maps are.
SynthesizedMaps exemplar_maps(const Exemplar& exemplar) {
  CoordinateMap identity;
  identity.width = exemplar.width();
  identity.height = exemplar.height_px();
  identity.texel.reserve(static_cast<std::size_t>(identity.width) * identity.height);
  for (int y = 0; y < identity.height; ++y)
    for (int x = 0; x < identity.width; ++x) identity.texel.push_back({x, y});
  return transfer_maps(exemplar, identity);
}

MapPlacement placement_of(const SurfaceSynthesis& synthesis, double relief) {
  MapPlacement placement;
  placement.texel_size = synthesis.texel_size;
  placement.relief = relief;
  return placement;
}

class SurfaceField final : public core::Field {
 public:
  SurfaceField(const Exemplar& exemplar, SurfaceSynthesis synthesis, double relief,
               nlohmann::json parameters)
      : sampler_(exemplar_maps(exemplar), placement_of(synthesis, relief), detail::MapEdges::clamp),
        locator_(synthesis.mesh),
        parameters_(std::move(parameters)) {
    position_.resize(synthesis.mesh.n_vertices());
    for (const surfaces::TriMesh::VertexHandle v : synthesis.mesh.vertices()) {
      const surfaces::TriMesh::Point& p = synthesis.mesh.point(v);
      position_[static_cast<std::size_t>(v.idx())] = {p[0], p[1], p[2]};
    }
    right_ = std::move(synthesis.right);
    up_ = std::move(synthesis.up);
    coord_ = std::move(synthesis.coord);
    texel_size_ = synthesis.texel_size;
  }

  void evaluate(std::span<const core::SurfaceSample> samples,
                std::span<core::FieldSample> out) const override {
    std::vector<glm::dvec3> points(samples.size());
    for (std::size_t s = 0; s < samples.size(); ++s) points[s] = samples[s].position;
    std::vector<surfaces::SurfacePoint> nearest(samples.size());
    locator_.closest(points, nearest);
    for (std::size_t s = 0; s < samples.size(); ++s) {
      const std::array<std::size_t, 3> corner = locator_.face_vertices(nearest[s].face);
      core::FieldSample& o = out[s];
      o = {};
      for (int k = 0; k < 3; ++k) {
        const std::size_t u = corner[static_cast<std::size_t>(k)];
        const float w = static_cast<float>(nearest[s].barycentric[static_cast<std::size_t>(k)]);
        if (w == 0.0f) continue;
        const glm::dvec3 d = points[s] - position_[u];
        const double x = static_cast<double>(coord_[u].x) + glm::dot(d, right_[u]) / texel_size_;
        const double y = static_cast<double>(coord_[u].y) - glm::dot(d, up_[u]) / texel_size_;
        const detail::MapValue v = sampler_.at(x, y);
        o.color += w * v.color;
        o.height += w * v.height;
        o.height_gradient += w * (v.slope.x * glm::vec3(right_[u]) + v.slope.y * glm::vec3(up_[u]));
      }
    }
  }

  float height_amplitude() const override { return sampler_.amplitude(); }
  std::string generator() const override { return "synthesis:surface"; }
  nlohmann::json parameters() const override { return parameters_; }

 private:
  detail::MapSampler sampler_;
  surfaces::SurfaceLocator locator_;
  nlohmann::json parameters_;
  std::vector<glm::dvec3> position_, right_, up_;
  std::vector<glm::vec2> coord_;
  double texel_size_ = 1.0;
};

}  // namespace

std::unique_ptr<core::Field> make_surface_field(const Exemplar& exemplar,
                                                SurfaceSynthesis synthesis, double relief,
                                                nlohmann::json parameters) {
  return std::make_unique<SurfaceField>(exemplar, std::move(synthesis), relief,
                                        std::move(parameters));
}

}  // namespace texgen::synthesis
