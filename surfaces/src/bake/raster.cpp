#include "bake/raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace texgen::surfaces::detail {

namespace {

constexpr int kTile = 64;  // texels per tile edge

/// Texel index range [first, last] along one axis, clipped to the map; empty if last < first.
struct Span1d {
  int first = 0, last = -1;
};

Span1d texel_span(double lo, double hi, double dilation, int size) {
  const double first = std::max(std::ceil(lo - dilation), 0.0);
  const double last = std::min(std::floor(hi + dilation), static_cast<double>(size - 1));
  if (!(first <= last)) return {};
  return {static_cast<int>(first), static_cast<int>(last)};
}

/// The texels a face may own: its texel-space bounding box grown by the dilation.
struct FaceBox {
  Span1d x, y;
  bool empty() const { return x.last < x.first || y.last < y.first; }
};

FaceBox face_box(const BakeFace& face, int size, int dilation) {
  const glm::dvec2* t = face.texel;
  const double d = static_cast<double>(dilation);
  return {
      texel_span(std::min({t[0].x, t[1].x, t[2].x}), std::max({t[0].x, t[1].x, t[2].x}), d, size),
      texel_span(std::min({t[0].y, t[1].y, t[2].y}), std::max({t[0].y, t[1].y, t[2].y}), d, size)};
}

/// Faces overlapping each tile, in ascending face order.
std::vector<std::vector<std::int32_t>> bin_faces(std::span<const BakeFace> faces, int size,
                                                 int dilation, int tiles_per_row) {
  std::vector<std::vector<std::int32_t>> bins(static_cast<std::size_t>(tiles_per_row) *
                                              static_cast<std::size_t>(tiles_per_row));
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (!faces[f].rasterisable) continue;
    const FaceBox box = face_box(faces[f], size, dilation);
    if (box.empty()) continue;
    for (int ty = box.y.first / kTile; ty <= box.y.last / kTile; ++ty) {
      for (int tx = box.x.first / kTile; tx <= box.x.last / kTile; ++tx) {
        bins[static_cast<std::size_t>(ty * tiles_per_row + tx)].push_back(
            static_cast<std::int32_t>(f));
      }
    }
  }
  return bins;
}

/// The texels of one tile.
struct TileBounds {
  int x0, y0, x1, y1;  // inclusive
};

/// Visits the texels of `box` inside `tile` as (i, j, texel index).
template <typename Visit>
void for_each_texel(const FaceBox& box, const TileBounds& tile, int size, const Visit& visit) {
  for (int j = std::max(box.y.first, tile.y0); j <= std::min(box.y.last, tile.y1); ++j) {
    const std::size_t row = static_cast<std::size_t>(j) * static_cast<std::size_t>(size);
    for (int i = std::max(box.x.first, tile.x0); i <= std::min(box.x.last, tile.x1); ++i) {
      visit(i, j, row + static_cast<std::size_t>(i));
    }
  }
}

/// First pass over a tile: texels whose centre a face contains, the lowest face first.
void cover_tile(std::span<const BakeFace> faces, std::span<const std::int32_t> bin,
                const TileBounds& tile, TexelOwners& owners) {
  for (const std::int32_t f : bin) {
    const BakeFace& face = faces[static_cast<std::size_t>(f)];
    for_each_texel(face_box(face, owners.size, 0), tile, owners.size,
                   [&](int i, int j, std::size_t texel) {
                     if (owners.kind[texel] == TexelKind::covered) return;  // a lower face has it
                     if (!face.triangle.contains(glm::dvec2(i, j))) return;
                     owners.kind[texel] = TexelKind::covered;
                     owners.face[texel] = f;
                   });
  }
}

/// Second pass: uncovered texels within Chebyshev distance `dilation` of a face go to the
/// nearest face (strictly nearer wins, so the lowest index keeps ties). `nearest` is scratch.
void dilate_tile(std::span<const BakeFace> faces, std::span<const std::int32_t> bin,
                 const TileBounds& tile, int dilation, TexelOwners& owners,
                 std::vector<double>& nearest) {
  std::fill(nearest.begin(), nearest.end(), std::numeric_limits<double>::infinity());
  const double d = static_cast<double>(dilation);
  for (const std::int32_t f : bin) {
    const BakeFace& face = faces[static_cast<std::size_t>(f)];
    const Triangle2d& triangle = face.triangle;
    for_each_texel(face_box(face, owners.size, dilation), tile, owners.size,
                   [&](int i, int j, std::size_t texel) {
                     if (owners.kind[texel] == TexelKind::covered) return;
                     const glm::dvec2 q(i, j);
                     if (!triangle.within_chebyshev(q, d)) return;
                     const glm::dvec2 diff = triangle.point(triangle.nearest_barycentric(q)) - q;
                     const double distance2 = glm::dot(diff, diff);
                     double& best =
                         nearest[static_cast<std::size_t>((j - tile.y0) * kTile + (i - tile.x0))];
                     if (!(distance2 < best)) return;
                     best = distance2;
                     owners.kind[texel] = TexelKind::border;
                     owners.face[texel] = f;
                   });
  }
}

}  // namespace

TexelOwners rasterise_atlas(std::span<const BakeFace> faces, int size, int edge_dilation) {
  TexelOwners owners;
  owners.size = size;
  const std::size_t texels = static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
  owners.face.assign(texels, -1);
  owners.kind.assign(texels, TexelKind::gutter);

  const int tiles_per_row = (size + kTile - 1) / kTile;
  const auto bins = bin_faces(faces, size, edge_dilation, tiles_per_row);
  tbb::parallel_for(tbb::blocked_range<int>(0, tiles_per_row * tiles_per_row),
                    [&](const tbb::blocked_range<int>& tiles) {
                      std::vector<double> nearest(static_cast<std::size_t>(kTile * kTile));
                      for (int t = tiles.begin(); t != tiles.end(); ++t) {
                        const int x0 = (t % tiles_per_row) * kTile;
                        const int y0 = (t / tiles_per_row) * kTile;
                        const TileBounds tile{x0, y0, std::min(x0 + kTile, size) - 1,
                                              std::min(y0 + kTile, size) - 1};
                        const auto& bin = bins[static_cast<std::size_t>(t)];
                        cover_tile(faces, bin, tile, owners);
                        if (edge_dilation > 0) {
                          dilate_tile(faces, bin, tile, edge_dilation, owners, nearest);
                        }
                      }
                    });
  for (const TexelKind kind : owners.kind) {
    owners.covered += kind == TexelKind::covered ? 1 : 0;
    owners.border += kind == TexelKind::border ? 1 : 0;
  }
  return owners;
}

}  // namespace texgen::surfaces::detail
