#pragma once
// Where each vertex's neighbourhood samples come from: a disc around the vertex unfolded
// into its tangent frame (discrete exponential map: Dijkstra over the edges, each vertex
// placed from its parent by the edge projected onto the vertex's frame carried there), then
// for every sample of the (2r+1)^2 grid the disc vertex nearest to it and the offset from
// that vertex to the sample in that vertex's own frame. Also the coherent candidates: the
// coordinate each nearby disc vertex implies for the centre.

#include <vector>

#include <glm/vec2.hpp>

#include "surface/surface_level.hpp"

namespace texgen::synthesis::surface {

struct NeighbourhoodTables {
  int samples = 0;                       ///< (2r+1)^2 per vertex, row-major (rows down)
  std::vector<int> sample_vertex;        ///< vertex count * samples
  std::vector<glm::vec2> sample_offset;  ///< exemplar texels from that vertex's coordinate
  std::vector<int> candidate_start;      ///< CSR by vertex
  std::vector<int> candidate_vertex;
  std::vector<glm::vec2> candidate_offset;  ///< centre's coordinate = vertex's + offset
  double mean_disc_size = 0.0;
};

/// Tables for neighbourhoods of half-width `radius` samples, `spacing` texels apart, on
/// `level` with `texel_size` object units per texel. Parallel (TBB), deterministic.
NeighbourhoodTables build_neighbourhood_tables(const SurfaceLevel& level, double texel_size,
                                               int radius, int spacing);

}  // namespace texgen::synthesis::surface
