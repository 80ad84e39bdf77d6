#include "texgen/surfaces/mesh/info.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <glm/geometric.hpp>

#include "mesh/face_geometry.hpp"
#include "mesh/union_find.hpp"

namespace texgen::surfaces {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

struct Halfedge {
  std::uint64_t key;  // undirected edge: (min vertex << 32) | max vertex
  std::uint32_t face;
  std::uint32_t from_corner;  // global corner indices
  std::uint32_t to_corner;
};

struct BoundaryHalfedge {
  std::uint32_t from;
  std::uint32_t to;
};

bool repeats_vertex(std::span<const std::uint32_t> face) {
  for (std::size_t i = 0; i < face.size(); ++i) {
    for (std::size_t j = i + 1; j < face.size(); ++j) {
      if (face[i] == face[j]) return true;
    }
  }
  return false;
}

bool finite(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// Inspection of one RawMesh's face lists; the steps run in the order they are declared.
class Inspector {
 public:
  explicit Inspector(const RawMesh& raw) : raw_(raw) {}

  MeshInfo run() {
    info_.source = raw_.source;
    info_.format = raw_.format;
    info_.vertices = raw_.positions.size();
    info_.faces = raw_.face_count();
    info_.has_uvs = raw_.has_uvs();
    measure_vertices();
    classify_faces();
    count_duplicates();
    collect_edges();
    find_components();
    find_non_manifold_vertices();
    trace_boundary_loops();
    check_orientability();
    summarise_components();
    return info_;
  }

 private:
  void measure_vertices() {
    bool any = false;
    for (const glm::dvec3& p : raw_.positions) {
      if (!finite(p)) {
        ++info_.non_finite_vertices;
        continue;
      }
      info_.bbox_min = any ? glm::min(info_.bbox_min, p) : p;
      info_.bbox_max = any ? glm::max(info_.bbox_max, p) : p;
      any = true;
    }
  }

  // Faces repeating a vertex are degenerate and take no part in the topology.
  void classify_faces() {
    std::vector<bool> used(raw_.positions.size(), false);
    topological_.assign(raw_.face_count(), true);
    std::vector<glm::dvec3> corners;
    for (std::size_t f = 0; f < raw_.face_count(); ++f) {
      const auto face = raw_.face(f);
      info_.triangles += face.size() >= 3 ? face.size() - 2 : 0;
      for (const std::uint32_t v : face) used[v] = true;
      if (face.size() < 3 || repeats_vertex(face)) {
        topological_[f] = false;
        ++info_.degenerate_faces;
        continue;
      }
      corners.clear();
      for (const std::uint32_t v : face) corners.push_back(raw_.positions[v]);
      if (detail::has_zero_area(corners)) ++info_.degenerate_faces;
    }
    info_.unreferenced_vertices =
        static_cast<std::size_t>(std::count(used.begin(), used.end(), false));
  }

  void count_duplicates() {
    std::vector<std::uint32_t> sorted(raw_.corner_vertices);
    for (std::size_t f = 0; f < raw_.face_count(); ++f) {
      std::sort(sorted.begin() + raw_.face_starts[f], sorted.begin() + raw_.face_starts[f + 1]);
    }
    std::vector<std::uint32_t> order(raw_.face_count());
    std::iota(order.begin(), order.end(), 0u);
    auto key = [&](std::uint32_t f) {
      return std::span<const std::uint32_t>(sorted.data() + raw_.face_starts[f],
                                            raw_.face_starts[f + 1] - raw_.face_starts[f]);
    };
    auto less = [&](std::uint32_t a, std::uint32_t b) {
      const auto ka = key(a);
      const auto kb = key(b);
      if (ka.size() != kb.size()) return ka.size() < kb.size();
      return std::lexicographical_compare(ka.begin(), ka.end(), kb.begin(), kb.end());
    };
    std::sort(order.begin(), order.end(), less);
    for (std::size_t i = 1; i < order.size(); ++i) {
      if (!less(order[i - 1], order[i])) ++info_.duplicate_faces;
    }
  }

  void collect_edges() {
    for (std::uint32_t f = 0; f < raw_.face_count(); ++f) {
      if (!topological_[f]) continue;
      const std::uint32_t start = raw_.face_starts[f];
      const std::uint32_t n = raw_.face_starts[f + 1] - start;
      for (std::uint32_t k = 0; k < n; ++k) {
        const std::uint32_t from = start + k;
        const std::uint32_t to = start + (k + 1) % n;
        const std::uint64_t a = raw_.corner_vertices[from];
        const std::uint64_t b = raw_.corner_vertices[to];
        halfedges_.push_back({(std::min(a, b) << 32) | std::max(a, b), f, from, to});
      }
    }
    std::sort(halfedges_.begin(), halfedges_.end(), [](const Halfedge& x, const Halfedge& y) {
      return x.key != y.key ? x.key < y.key : x.from_corner < y.from_corner;
    });
    for (std::size_t i = 0; i < halfedges_.size();) {
      std::size_t j = i;
      while (j < halfedges_.size() && halfedges_[j].key == halfedges_[i].key) ++j;
      classify_edge(i, j - i);
      i = j;
    }
  }

  void classify_edge(std::size_t first, std::size_t count) {
    ++info_.edges;
    const Halfedge& h = halfedges_[first];
    edge_vertices_.push_back(static_cast<std::uint32_t>(h.key >> 32));
    if (count == 1) {
      ++info_.boundary_edges;
      boundary_.push_back({raw_.corner_vertices[h.from_corner], raw_.corner_vertices[h.to_corner]});
      return;
    }
    if (count > 2) {
      ++info_.non_manifold_edges;
      non_manifold_edge_vertices_.push_back(static_cast<std::uint32_t>(h.key >> 32));
      return;
    }
    const Halfedge& g = halfedges_[first + 1];
    const bool same_direction =
        raw_.corner_vertices[h.from_corner] == raw_.corner_vertices[g.from_corner];
    if (same_direction) ++info_.inconsistently_oriented_edges;
    face_links_.push_back({h.face, g.face, same_direction});
    if (raw_.has_uvs()) {
      // Corner of g at h's from-vertex, and at h's to-vertex.
      const std::uint32_t g_at_from = same_direction ? g.from_corner : g.to_corner;
      const std::uint32_t g_at_to = same_direction ? g.to_corner : g.from_corner;
      if (raw_.corner_uvs[h.from_corner] != raw_.corner_uvs[g_at_from] ||
          raw_.corner_uvs[h.to_corner] != raw_.corner_uvs[g_at_to]) {
        ++info_.uv_seam_edges;
      }
    }
  }

  void find_components() {
    detail::UnionFind sets(raw_.positions.size());
    std::vector<bool> in_topology(raw_.positions.size(), false);
    for (std::size_t f = 0; f < raw_.face_count(); ++f) {
      if (!topological_[f]) continue;
      const auto face = raw_.face(f);
      for (const std::uint32_t v : face) {
        in_topology[v] = true;
        sets.unite(face[0], v);
      }
    }
    component_of_vertex_.assign(raw_.positions.size(), kNone);
    std::vector<std::uint32_t> id_of_root(raw_.positions.size(), kNone);
    for (std::uint32_t v = 0; v < raw_.positions.size(); ++v) {
      if (!in_topology[v]) continue;
      const std::uint32_t root = sets.find(v);
      if (id_of_root[root] == kNone) {
        id_of_root[root] = static_cast<std::uint32_t>(info_.component_details.size());
        info_.component_details.emplace_back();
      }
      component_of_vertex_[v] = id_of_root[root];
      ++info_.component_details[id_of_root[root]].vertices;
    }
    info_.components = info_.component_details.size();
    for (std::size_t f = 0; f < raw_.face_count(); ++f) {
      if (topological_[f]) ++component(raw_.face(f)[0]).faces;
    }
    for (const std::uint32_t v : edge_vertices_) ++component(v).edges;
    for (const std::uint32_t v : non_manifold_edge_vertices_) component(v).manifold = false;
  }

  ComponentInfo& component(std::uint32_t vertex) {
    return info_.component_details[component_of_vertex_[vertex]];
  }

  // A vertex is non-manifold when its faces form more than one fan: corners at the vertex
  // are joined when their faces share an edge out of it.
  void find_non_manifold_vertices() {
    struct Spoke {
      std::uint32_t vertex, neighbour, corner;
    };
    std::vector<Spoke> spokes;
    spokes.reserve(2 * raw_.corner_count());
    for (std::uint32_t f = 0; f < raw_.face_count(); ++f) {
      if (!topological_[f]) continue;
      const std::uint32_t start = raw_.face_starts[f];
      const std::uint32_t n = raw_.face_starts[f + 1] - start;
      for (std::uint32_t k = 0; k < n; ++k) {
        const std::uint32_t corner = start + k;
        const std::uint32_t v = raw_.corner_vertices[corner];
        spokes.push_back({v, raw_.corner_vertices[start + (k + 1) % n], corner});
        spokes.push_back({v, raw_.corner_vertices[start + (k + n - 1) % n], corner});
      }
    }
    std::sort(spokes.begin(), spokes.end(), [](const Spoke& a, const Spoke& b) {
      return a.vertex != b.vertex         ? a.vertex < b.vertex
             : a.neighbour != b.neighbour ? a.neighbour < b.neighbour
                                          : a.corner < b.corner;
    });
    detail::UnionFind fans(raw_.corner_count());
    for (std::size_t i = 1; i < spokes.size(); ++i) {
      if (spokes[i].vertex == spokes[i - 1].vertex &&
          spokes[i].neighbour == spokes[i - 1].neighbour) {
        fans.unite(spokes[i - 1].corner, spokes[i].corner);
      }
    }
    std::vector<std::pair<std::uint32_t, std::uint32_t>> vertex_fan;
    vertex_fan.reserve(spokes.size() / 2);
    for (const Spoke& s : spokes) vertex_fan.emplace_back(s.vertex, fans.find(s.corner));
    std::sort(vertex_fan.begin(), vertex_fan.end());
    vertex_fan.erase(std::unique(vertex_fan.begin(), vertex_fan.end()), vertex_fan.end());
    for (std::size_t i = 1; i < vertex_fan.size(); ++i) {
      // Count each vertex once, at its second fan.
      if (vertex_fan[i].first == vertex_fan[i - 1].first &&
          (i < 2 || vertex_fan[i - 2].first != vertex_fan[i].first)) {
        ++info_.non_manifold_vertices;
        component(vertex_fan[i].first).manifold = false;
      }
    }
  }

  // Follows boundary edges vertex to vertex, preferring the edge leaving in the faces'
  // direction and otherwise any unused one (a Moebius strip's boundary runs against itself
  // halfway). A loop closes when it returns to its start vertex, so two loops touching at a
  // pinched vertex count as two.
  void trace_boundary_loops() {
    const std::size_t n = boundary_.size();
    std::vector<std::pair<std::uint32_t, std::uint32_t>> incident;  // (vertex, edge)
    incident.reserve(2 * n);
    for (std::uint32_t e = 0; e < n; ++e) {
      incident.emplace_back(boundary_[e].from, e);
      incident.emplace_back(boundary_[e].to, e);
    }
    std::sort(incident.begin(), incident.end());
    std::vector<bool> used(n, false);
    auto next_at = [&](std::uint32_t v) -> std::size_t {
      auto it = std::lower_bound(incident.begin(), incident.end(), std::pair{v, 0u});
      std::size_t against = n;
      for (; it != incident.end() && it->first == v; ++it) {
        if (used[it->second]) continue;
        if (boundary_[it->second].from == v) return it->second;
        against = std::min<std::size_t>(against, it->second);
      }
      return against;
    };
    for (std::size_t start = 0; start < n; ++start) {
      if (used[start]) continue;
      used[start] = true;
      ++info_.boundary_loops;
      ++component(boundary_[start].from).boundary_loops;
      std::uint32_t at = boundary_[start].to;
      while (at != boundary_[start].from) {
        const std::size_t next = next_at(at);
        if (next == n) break;  // an open chain: cannot happen on a closed boundary
        used[next] = true;
        at = boundary_[next].from == at ? boundary_[next].to : boundary_[next].from;
      }
    }
  }

  // Propagates one orientation across manifold edges; a contradiction means the component
  // cannot be oriented (a Moebius strip).
  void check_orientability() {
    std::vector<std::vector<std::pair<std::uint32_t, bool>>> links(raw_.face_count());
    for (const FaceLink& l : face_links_) {
      links[l.a].emplace_back(l.b, l.same_direction);
      links[l.b].emplace_back(l.a, l.same_direction);
    }
    std::vector<signed char> sign(raw_.face_count(), 0);
    std::vector<std::uint32_t> stack;
    for (std::uint32_t f = 0; f < raw_.face_count(); ++f) {
      if (!topological_[f] || sign[f] != 0) continue;
      sign[f] = 1;
      stack.push_back(f);
      while (!stack.empty()) {
        const std::uint32_t g = stack.back();
        stack.pop_back();
        for (const auto& [h, same] : links[g]) {
          const signed char want = static_cast<signed char>(same ? -sign[g] : sign[g]);
          if (sign[h] == 0) {
            sign[h] = want;
            stack.push_back(h);
          } else if (sign[h] != want) {
            component(raw_.face(h)[0]).orientable = false;
          }
        }
      }
    }
  }

  void summarise_components() {
    bool all_have_genus = info_.components > 0;
    long genus = 0;
    for (ComponentInfo& c : info_.component_details) {
      c.euler_characteristic =
          static_cast<long>(c.vertices) - static_cast<long>(c.edges) + static_cast<long>(c.faces);
      info_.euler_characteristic += c.euler_characteristic;
      const long twice_genus = 2 - c.euler_characteristic - static_cast<long>(c.boundary_loops);
      if (c.manifold && c.orientable && twice_genus >= 0 && twice_genus % 2 == 0) {
        c.genus = twice_genus / 2;
        genus += *c.genus;
      } else {
        all_have_genus = false;
      }
    }
    if (all_have_genus) info_.genus = genus;
  }

  struct FaceLink {
    std::uint32_t a, b;
    bool same_direction;
  };

  const RawMesh& raw_;
  MeshInfo info_;
  std::vector<bool> topological_;
  std::vector<Halfedge> halfedges_;
  std::vector<std::uint32_t> edge_vertices_;  // one endpoint per distinct edge
  std::vector<std::uint32_t> non_manifold_edge_vertices_;
  std::vector<BoundaryHalfedge> boundary_;
  std::vector<FaceLink> face_links_;
  std::vector<std::uint32_t> component_of_vertex_;
};

}  // namespace

double MeshInfo::bbox_diagonal() const {
  return glm::length(bbox_max - bbox_min);
}

MeshInfo inspect(const RawMesh& raw) {
  MeshInfo info = Inspector(raw).run();
  if (info.non_finite_vertices == 0) {
    info.non_manifold_faces = build_surface_mesh(raw).build.non_manifold_faces;
  }
  return info;
}

MeshInfo inspect(const SurfaceMesh& mesh) {
  MeshInfo info = Inspector(to_raw_mesh(mesh)).run();
  info.non_manifold_faces = mesh.build.non_manifold_faces;
  return info;
}

}  // namespace texgen::surfaces
