// build_atlas(): charts grown, their boundaries straightened, flattened (split and redone
// until valid), merged while the merged charts stay valid, sprawling ones split again, packed,
// written.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "atlas/charts.hpp"
#include "atlas/compact.hpp"
#include "atlas/faces.hpp"
#include "atlas/flatten.hpp"
#include "atlas/layout.hpp"
#include "atlas/merge.hpp"
#include "atlas/packing.hpp"
#include "atlas/straighten.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/atlas/uv_atlas.hpp"

namespace texgen::surfaces {

namespace {

using detail::ChartFaces;
using detail::ChartLayout;

void check_options(const AtlasOptions& o, const std::string& subject) {
  auto fail = [&](const std::string& why) { throw core::Error(subject, why); };
  if (o.map_size < 16 || o.map_size > 65536) {
    fail("atlas map size " + std::to_string(o.map_size) + " must be in [16, 65536] texels");
  }
  if (!(o.texels_per_unit >= 0.0) || !std::isfinite(o.texels_per_unit)) {
    fail("texels per unit must be >= 0 (0 = as dense as the map allows)");
  }
  if (o.padding_texels < 0 || o.padding_texels > o.map_size / 4) {
    fail("atlas padding " + std::to_string(o.padding_texels) + " must be in [0, map size / 4]");
  }
  if (!(o.max_normal_deviation_deg > 0.0 && o.max_normal_deviation_deg < 90.0)) {
    fail("max normal deviation must be in (0, 90) degrees");
  }
  if (!(o.max_stretch >= 1.0) || !std::isfinite(o.max_stretch)) {
    fail("max chart stretch must be >= 1 (1 = isometric)");
  }
}

}  // namespace

AtlasReport build_atlas(SurfaceMesh& surface, const AtlasOptions& options,
                        core::Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const std::string subject = surface.source.empty() ? "uv atlas" : surface.source;
  check_options(options, subject);
  const detail::AtlasFaces table = detail::collect_atlas_faces(surface.mesh);
  if (table.present_faces == 0) throw core::Error(subject, "the mesh has no faces to atlas");

  std::vector<ChartFaces> charts =
      detail::grow_charts(table, options.max_normal_deviation_deg * std::numbers::pi / 180.0);
  detail::straighten_boundaries(table, charts);
  for (std::uint32_t f = 0; f < table.faces.size(); ++f) {
    if (table.faces[f].present && table.faces[f].degenerate) charts.push_back({f});
  }
  std::size_t splits = 0;
  std::vector<ChartLayout> layouts =
      detail::flatten_all(table, std::move(charts), options.max_stretch, splits, progress);
  std::size_t merges = 0;
  layouts = detail::merge_charts(table, std::move(layouts), options.max_stretch, merges);
  layouts = detail::split_sprawling_charts(
      table, std::move(layouts), options.max_stretch,
      {options.map_size, options.padding_texels, options.texels_per_unit}, splits);

  const detail::PackResult packed = detail::pack_charts(
      layouts, {options.map_size, options.padding_texels, options.texels_per_unit});

  TriMesh& mesh = surface.mesh;
  for (const ChartLayout& layout : layouts) {
    for (std::size_t i = 0; i < layout.faces.size(); ++i) {
      const detail::AtlasFace& face = table.faces[layout.faces[i]];
      for (std::size_t k = 0; k < 3; ++k) {
        const glm::dvec2& t = layout.uv[layout.corners[i][k]];
        mesh.set_texcoord2D(TriMesh::HalfedgeHandle(static_cast<int>(face.halfedge[k])),
                            TriMesh::TexCoord2D(t.x, t.y));
      }
    }
  }
  surface.has_uvs = true;

  AtlasReport report = measure_atlas(surface, options.map_size);
  report.texels_per_unit = packed.texels_per_unit;
  report.splits = splits;
  report.merges = merges;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace texgen::surfaces
