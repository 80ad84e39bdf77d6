#pragma once
// Independent checks of a uv atlas for the atlas tests: uv-connected charts found by a flood
// fill, every triangle rasterised into a texel grid (a texel is claimed when the triangle
// overlaps its interior), and the texel distances between different charts measured.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces::testing {

struct AtlasCheck {
  std::size_t charts = 0;            ///< uv-connected pieces
  std::size_t bad_uvs = 0;           ///< corners with non-finite uvs or outside [0, 1]
  std::size_t flipped = 0;           ///< triangles with uv signed area <= 0
  std::size_t shared_texels = 0;     ///< texels claimed by two or more charts
  std::size_t padding_breaches = 0;  ///< texels within `padding` of another chart or border
};

namespace atlas_check_detail {

using Uv = std::array<double, 2>;

inline double cross(const Uv& a, const Uv& b, const Uv& p) {
  return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
}

// True when the counter-clockwise triangle t overlaps the open box [x0,x1] x [y0,y1]
// (separating axis test: box axes, then the three edge normals).
inline bool overlaps_box(const std::array<Uv, 3>& t, double x0, double y0, double x1, double y1) {
  for (std::size_t axis = 0; axis < 2; ++axis) {
    const double low = axis == 0 ? x0 : y0;
    const double high = axis == 0 ? x1 : y1;
    if (std::max({t[0][axis], t[1][axis], t[2][axis]}) <= low) return false;
    if (std::min({t[0][axis], t[1][axis], t[2][axis]}) >= high) return false;
  }
  for (std::size_t k = 0; k < 3; ++k) {
    const Uv& a = t[k];
    const Uv& b = t[(k + 1) % 3];
    const double best = std::max({cross(a, b, {x0, y0}), cross(a, b, {x1, y0}),
                                  cross(a, b, {x0, y1}), cross(a, b, {x1, y1})});
    if (best <= 0.0) return false;
  }
  return true;
}

}  // namespace atlas_check_detail

/// Checks the atlas in mesh's halfedge uvs for a map_size^2 map with `padding` texels.
inline AtlasCheck check_atlas(const SurfaceMesh& surface, int map_size, int padding) {
  using namespace atlas_check_detail;
  const TriMesh& mesh = surface.mesh;
  AtlasCheck check;
  auto uv_of = [&](TriMesh::HalfedgeHandle h) {
    const auto& t = mesh.texcoord2D(h);
    return Uv{t[0], t[1]};
  };
  // Charts: flood fill across edges whose two sides agree on both end uvs.
  std::vector<int> chart(mesh.n_faces(), -1);
  for (const auto start : mesh.faces()) {
    if (chart[static_cast<std::size_t>(start.idx())] >= 0) continue;
    const int id = static_cast<int>(check.charts++);
    std::vector<TriMesh::FaceHandle> stack{start};
    chart[static_cast<std::size_t>(start.idx())] = id;
    while (!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      for (const auto h : mesh.fh_range(f)) {
        const auto o = mesh.opposite_halfedge_handle(h);
        const auto g = mesh.face_handle(o);
        if (!g.is_valid() || chart[static_cast<std::size_t>(g.idx())] >= 0) continue;
        const bool same = uv_of(h) == uv_of(mesh.prev_halfedge_handle(o)) &&
                          uv_of(o) == uv_of(mesh.prev_halfedge_handle(h));
        if (!same) continue;
        chart[static_cast<std::size_t>(g.idx())] = id;
        stack.push_back(g);
      }
    }
  }
  // Rasterise: owner chart per texel, -2 when claimed by two charts.
  const auto n = static_cast<std::size_t>(map_size);
  std::vector<int> owner(n * n, -1);
  const double scale = map_size;
  for (const auto f : mesh.faces()) {
    std::array<Uv, 3> t{};
    std::size_t k = 0;
    for (const auto h : mesh.fh_range(f)) {
      const Uv uv = uv_of(h);
      for (const double c : uv) {
        if (!std::isfinite(c) || c < 0.0 || c > 1.0) ++check.bad_uvs;
      }
      t[k++] = {uv[0] * scale, uv[1] * scale};
    }
    if (!(cross(t[0], t[1], t[2]) > 0.0)) {
      ++check.flipped;
      continue;
    }
    const int id = chart[static_cast<std::size_t>(f.idx())];
    const auto lo = [&](std::size_t axis) {
      const double v = std::min({t[0][axis], t[1][axis], t[2][axis]});
      return std::clamp(static_cast<int>(std::floor(v)), 0, map_size - 1);
    };
    const auto hi = [&](std::size_t axis) {
      const double v = std::max({t[0][axis], t[1][axis], t[2][axis]});
      return std::clamp(static_cast<int>(std::floor(v)), 0, map_size - 1);
    };
    for (int y = lo(1); y <= hi(1); ++y) {
      for (int x = lo(0); x <= hi(0); ++x) {
        if (!overlaps_box(t, x, y, x + 1.0, y + 1.0)) continue;
        int& o = owner[static_cast<std::size_t>(y) * n + static_cast<std::size_t>(x)];
        if (o == -1) {
          o = id;
        } else if (o != id && o != -2) {
          o = -2;
          ++check.shared_texels;
        }
      }
    }
  }
  // Padding: no texel of another chart (or the border) within `padding` texels (Chebyshev)
  // of a chart's edge texels (interior texels cannot be closer than those).
  auto at = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= map_size || y >= map_size) return -1;
    return owner[static_cast<std::size_t>(y) * n + static_cast<std::size_t>(x)];
  };
  for (int y = 0; y < map_size; ++y) {
    for (int x = 0; x < map_size; ++x) {
      const int id = at(x, y);
      if (id < 0) continue;
      if (x < padding || y < padding || x >= map_size - padding || y >= map_size - padding) {
        ++check.padding_breaches;
        continue;
      }
      bool edge = false;
      for (int dy = -1; dy <= 1 && !edge; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) edge = edge || at(x + dx, y + dy) != id;
      }
      if (!edge) continue;
      bool breach = false;
      for (int dy = -padding; dy <= padding && !breach; ++dy) {
        for (int dx = -padding; dx <= padding; ++dx) {
          const int other = at(x + dx, y + dy);
          if (other != -1 && other != id) breach = true;
        }
      }
      if (breach) ++check.padding_breaches;
    }
  }
  return check;
}

}  // namespace texgen::surfaces::testing
