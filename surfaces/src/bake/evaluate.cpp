#include "bake/evaluate.hpp"

#include <cstddef>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "bake/samples.hpp"
#include "texgen/core/tangent_space_normal.hpp"

namespace texgen::surfaces::detail {

namespace {

/// Samples handed to Field::evaluate at once (as core::bake_tile).
constexpr std::size_t kChunk = 256;

/// Central differences over half a footprint along tangent and bitangent, for fields
/// without an analytic gradient (as core::bake_tile does). Zero where the footprint is 0.
void fill_numeric_gradients(const core::Field& field, std::span<const core::SurfaceSample> samples,
                            std::span<core::FieldSample> out) {
  const std::size_t n = samples.size();
  std::vector<core::SurfaceSample> shifted(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const core::SurfaceSample& s = samples[i];
    const double step = 0.5 * static_cast<double>(s.footprint);
    const glm::dvec3 t = glm::dvec3(s.tangent) * step;
    const glm::dvec3 b = glm::dvec3(s.bitangent) * step;
    for (std::size_t k = 0; k < 4; ++k) shifted[4 * i + k] = s;
    shifted[4 * i + 0].position += t;
    shifted[4 * i + 1].position -= t;
    shifted[4 * i + 2].position += b;
    shifted[4 * i + 3].position -= b;
  }
  std::vector<core::FieldSample> values(4 * n);
  field.evaluate(shifted, values);
  for (std::size_t i = 0; i < n; ++i) {
    const float step = samples[i].footprint;  // distance between the +/- samples
    if (!(step > 0.0f)) {
      out[i].height_gradient = glm::vec3(0.0f);
      continue;
    }
    const float du = (values[4 * i + 0].height - values[4 * i + 1].height) / step;
    const float dv = (values[4 * i + 2].height - values[4 * i + 3].height) / step;
    out[i].height_gradient = samples[i].tangent * du + samples[i].bitangent * dv;
  }
}

/// Per-thread buffers for one chunk.
struct ChunkBuffers {
  std::vector<core::SurfaceSample> samples;
  std::vector<core::FieldSample> results;
  std::vector<std::size_t> texels;
};

void evaluate_chunk(const core::Field& field, ChunkBuffers& chunk, const AtlasMaps& maps) {
  const std::span<const core::SurfaceSample> in(chunk.samples);
  chunk.results.resize(chunk.samples.size());
  const std::span<core::FieldSample> out(chunk.results);
  field.evaluate(in, out);
  if (!field.has_analytic_gradient()) fill_numeric_gradients(field, in, out);
  for (std::size_t c = 0; c < in.size(); ++c) {
    const std::size_t texel = chunk.texels[c];
    const glm::vec3 normal = core::tangent_space_normal(out[c].height_gradient, in[c]);
    for (glm::length_t k = 0; k < 3; ++k) {
      maps.color[3 * texel + static_cast<std::size_t>(k)] = out[c].color[k];
      maps.normal[3 * texel + static_cast<std::size_t>(k)] = normal[k];
    }
    maps.height[texel] = out[c].height;
  }
  chunk.samples.clear();
  chunk.texels.clear();
}

void evaluate_row(const core::Field& field, std::span<const BakeFace> faces,
                  const TexelOwners& owners, int j, const AtlasMaps& maps, ChunkBuffers& chunk) {
  const int size = owners.size;
  const std::size_t row = static_cast<std::size_t>(j) * static_cast<std::size_t>(size);
  for (int i = 0; i < size; ++i) {
    const std::size_t texel = row + static_cast<std::size_t>(i);
    const TexelKind kind = owners.kind[texel];
    if (kind == TexelKind::gutter) continue;
    const BakeFace& face = faces[static_cast<std::size_t>(owners.face[texel])];
    chunk.samples.push_back(texel_sample(face, kind, i, j, size));
    chunk.texels.push_back(texel);
    if (chunk.samples.size() == kChunk) evaluate_chunk(field, chunk, maps);
  }
  if (!chunk.samples.empty()) evaluate_chunk(field, chunk, maps);
}

}  // namespace

void evaluate_atlas(const core::Field& field, std::span<const BakeFace> faces,
                    const TexelOwners& owners, const AtlasMaps& maps, core::Progress& progress) {
  tbb::parallel_for(tbb::blocked_range<int>(0, owners.size),
                    [&](const tbb::blocked_range<int>& rows) {
                      ChunkBuffers chunk;
                      chunk.samples.reserve(kChunk);
                      chunk.texels.reserve(kChunk);
                      for (int j = rows.begin(); j != rows.end(); ++j) {
                        evaluate_row(field, faces, owners, j, maps, chunk);
                        progress.advance(1);
                      }
                    });
}

}  // namespace texgen::surfaces::detail
