#include "texgen/surfaces/mesh/generators.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "texgen/core/error.hpp"

namespace texgen::surfaces {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void require(bool ok, const std::string& what, const std::string& why) {
  if (!ok) throw core::Error(what, why);
}

using Tri = std::array<std::uint32_t, 3>;
using TriUv = std::array<glm::dvec2, 3>;

// The sphere's faces by band; band 0 touches the south pole, band rings-1 the north pole.
// Each ring of vertices has segments + 1 uv columns but segments vertices: the last column
// reuses vertex 0 of the ring with u = 1 (the seam).
struct SphereLayout {
  std::size_t rings, segments;
  std::uint32_t south() const { return 0; }
  std::uint32_t north() const { return static_cast<std::uint32_t>(1 + (rings - 1) * segments); }
  std::uint32_t ring_vertex(std::size_t ring, std::size_t segment) const {  // ring 1..rings-1
    return static_cast<std::uint32_t>(1 + (ring - 1) * segments + segment % segments);
  }
};

RawMesh sphere(std::size_t rings, std::size_t segments, std::size_t removed_rings, double radius,
               const std::string& name) {
  require(rings >= 2, name, "rings must be >= 2, got " + std::to_string(rings));
  require(segments >= 3, name, "segments must be >= 3, got " + std::to_string(segments));
  require(radius > 0.0, name, "radius must be > 0");
  RawMesh mesh;
  mesh.source = name;
  const SphereLayout layout{rings, segments};
  mesh.add_vertex({0.0, 0.0, -radius});
  // Without its top bands the sphere also loses the rings only they used.
  const std::size_t last_ring = removed_rings == 0 ? rings - 1 : rings - removed_rings;
  for (std::size_t r = 1; r <= last_ring; ++r) {
    const double theta = std::numbers::pi * static_cast<double>(r) / static_cast<double>(rings);
    for (std::size_t s = 0; s < segments; ++s) {
      const double phi = kTwoPi * static_cast<double>(s) / static_cast<double>(segments);
      mesh.add_vertex({radius * std::sin(theta) * std::cos(phi),
                       radius * std::sin(theta) * std::sin(phi), -radius * std::cos(theta)});
    }
  }
  if (removed_rings == 0) mesh.add_vertex({0.0, 0.0, radius});

  const auto u = [&](std::size_t s) {
    return static_cast<double>(s) / static_cast<double>(segments);
  };
  const auto v = [&](std::size_t r) { return static_cast<double>(r) / static_cast<double>(rings); };
  for (std::size_t band = 0; band + removed_rings < rings; ++band) {
    for (std::size_t s = 0; s < segments; ++s) {
      const double u0 = u(s);
      const double u1 = u(s + 1);
      const double um = 0.5 * (u0 + u1);
      if (band == 0) {
        const Tri t{layout.south(), layout.ring_vertex(1, s + 1), layout.ring_vertex(1, s)};
        const TriUv uv{glm::dvec2(um, 0.0), glm::dvec2(u1, v(1)), glm::dvec2(u0, v(1))};
        mesh.add_face(t, uv);
      } else if (band == rings - 1) {
        const Tri t{layout.ring_vertex(band, s), layout.ring_vertex(band, s + 1), layout.north()};
        const TriUv uv{glm::dvec2(u0, v(band)), glm::dvec2(u1, v(band)), glm::dvec2(um, 1.0)};
        mesh.add_face(t, uv);
      } else {
        const std::uint32_t a = layout.ring_vertex(band, s);
        const std::uint32_t b = layout.ring_vertex(band, s + 1);
        const std::uint32_t c = layout.ring_vertex(band + 1, s + 1);
        const std::uint32_t d = layout.ring_vertex(band + 1, s);
        const glm::dvec2 ua(u0, v(band)), ub(u1, v(band)), uc(u1, v(band + 1)), ud(u0, v(band + 1));
        mesh.add_face(Tri{a, b, c}, TriUv{ua, ub, uc});
        mesh.add_face(Tri{a, c, d}, TriUv{ua, uc, ud});
      }
    }
  }
  return mesh;
}

}  // namespace

RawMesh make_uv_sphere(std::size_t rings, std::size_t segments, double radius) {
  return sphere(rings, segments, 0, radius, "uv sphere");
}

RawMesh make_sphere_with_hole(std::size_t rings, std::size_t segments, std::size_t removed_rings,
                              double radius) {
  require(removed_rings >= 1 && removed_rings + 1 <= rings, "sphere with hole",
          "removed_rings must be in [1, rings - 1], got " + std::to_string(removed_rings));
  return sphere(rings, segments, removed_rings, radius, "sphere with hole");
}

RawMesh make_torus(std::size_t rings, std::size_t sides, double major_radius, double minor_radius) {
  require(rings >= 3 && sides >= 3, "torus", "rings and sides must be >= 3");
  require(major_radius > minor_radius && minor_radius > 0.0, "torus",
          "radii must satisfy major > minor > 0");
  RawMesh mesh;
  mesh.source = "torus";
  for (std::size_t i = 0; i < rings; ++i) {
    const double a = kTwoPi * static_cast<double>(i) / static_cast<double>(rings);
    for (std::size_t j = 0; j < sides; ++j) {
      const double b = kTwoPi * static_cast<double>(j) / static_cast<double>(sides);
      const double r = major_radius + minor_radius * std::cos(b);
      mesh.add_vertex({r * std::cos(a), r * std::sin(a), minor_radius * std::sin(b)});
    }
  }
  const auto vertex = [&](std::size_t i, std::size_t j) {
    return static_cast<std::uint32_t>((i % rings) * sides + j % sides);
  };
  const auto uv = [&](std::size_t i, std::size_t j) {
    return glm::dvec2(static_cast<double>(i) / static_cast<double>(rings),
                      static_cast<double>(j) / static_cast<double>(sides));
  };
  for (std::size_t i = 0; i < rings; ++i) {
    for (std::size_t j = 0; j < sides; ++j) {
      const Tri t0{vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)};
      const Tri t1{vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)};
      mesh.add_face(t0, TriUv{uv(i, j), uv(i + 1, j), uv(i + 1, j + 1)});
      mesh.add_face(t1, TriUv{uv(i, j), uv(i + 1, j + 1), uv(i, j + 1)});
    }
  }
  return mesh;
}

RawMesh make_cube(double size) {
  require(size > 0.0, "cube", "size must be > 0");
  RawMesh mesh;
  mesh.source = "cube";
  const double h = 0.5 * size;
  for (int i = 0; i < 8; ++i) {  // bit 0: x, bit 1: y, bit 2: z
    mesh.add_vertex({(i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h});
  }
  // Counter-clockwise seen from outside.
  const std::array<std::array<std::uint32_t, 4>, 6> quads{
      {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
  const std::array<glm::dvec2, 4> square{glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(1, 1),
                                         glm::dvec2(0, 1)};
  for (const auto& q : quads) mesh.add_face(q, square);
  return mesh;
}

RawMesh make_unit_square(std::size_t quads) {
  require(quads >= 1, "unit square", "quads must be >= 1");
  RawMesh mesh;
  mesh.source = "unit square";
  const double n = static_cast<double>(quads);
  for (std::size_t j = 0; j <= quads; ++j)
    for (std::size_t i = 0; i <= quads; ++i)
      mesh.add_vertex({static_cast<double>(i) / n, static_cast<double>(j) / n, 0.0});
  const auto at = [&](std::size_t x, std::size_t y) {
    return static_cast<std::uint32_t>(y * (quads + 1) + x);
  };
  const auto uv = [&](std::size_t x, std::size_t y) {
    return glm::dvec2(static_cast<double>(x) / n, static_cast<double>(y) / n);
  };
  for (std::size_t j = 0; j < quads; ++j)
    for (std::size_t i = 0; i < quads; ++i) {
      const std::array<std::uint32_t, 4> quad{at(i, j), at(i + 1, j), at(i + 1, j + 1),
                                              at(i, j + 1)};
      const std::array<glm::dvec2, 4> uvs{uv(i, j), uv(i + 1, j), uv(i + 1, j + 1), uv(i, j + 1)};
      mesh.add_face(quad, uvs);
    }
  return mesh;
}

RawMesh make_nonmanifold_fan(std::size_t fins) {
  require(fins >= 3, "non-manifold fan", "fins must be >= 3, got " + std::to_string(fins));
  RawMesh mesh;
  mesh.source = "non-manifold fan";
  mesh.add_vertex({0.0, 0.0, 0.0});
  mesh.add_vertex({0.0, 0.0, 1.0});
  for (std::size_t i = 0; i < fins; ++i) {
    const double a = kTwoPi * static_cast<double>(i) / static_cast<double>(fins);
    const std::uint32_t tip = mesh.add_vertex({std::cos(a), std::sin(a), 0.5});
    mesh.add_face({0, 1, tip});
  }
  return mesh;
}

RawMesh make_degenerate_strip(std::size_t quads) {
  require(quads >= 2, "degenerate strip", "quads must be >= 2, got " + std::to_string(quads));
  RawMesh mesh;
  mesh.source = "degenerate strip";
  for (std::size_t i = 0; i <= quads; ++i) {
    mesh.add_vertex({static_cast<double>(i), 0.0, 0.0});  // bottom: 2i
    mesh.add_vertex({static_cast<double>(i), 1.0, 0.0});  // top: 2i + 1
  }
  const auto bottom = [](std::size_t i) { return static_cast<std::uint32_t>(2 * i); };
  const auto top = [](std::size_t i) { return static_cast<std::uint32_t>(2 * i + 1); };
  for (std::size_t i = 0; i < quads; ++i) {
    mesh.add_face({bottom(i), bottom(i + 1), top(i + 1)});
    mesh.add_face({bottom(i), top(i + 1), top(i)});
  }
  // Zero area: three collinear bottom vertices, against the strip's bottom edges.
  mesh.add_face({bottom(2), bottom(1), bottom(0)});
  mesh.add_face({bottom(0), bottom(0), top(0)});  // repeated vertex
  mesh.add_face({bottom(0), bottom(1), top(1)});  // duplicate of the first triangle
  return mesh;
}

RawMesh make_soup(const RawMesh& mesh) {
  RawMesh soup;
  soup.source = mesh.source + " (soup)";
  soup.format = mesh.format;
  std::vector<std::uint32_t> corners;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    corners.clear();
    for (const std::uint32_t v : mesh.face(f))
      corners.push_back(soup.add_vertex(mesh.positions[v]));
    soup.add_face(corners, mesh.face_uvs(f));
  }
  return soup;
}

}  // namespace texgen::surfaces
