#pragma once
/// \file
/// The quality report of a synthesised output as the CLI and the benchmarks write it: the
/// whole output up to an edge, a centred crop beyond (the exact nearest-neighbour search
/// grows with the output's area).

#include <string>

#include <OpenImageIO/imagebuf.h>
#include <nlohmann/json_fwd.hpp>

#include "texgen/synthesis/quality/quality_report.hpp"

namespace texgen::synthesis {

/// Largest output edge measured whole; default of measure_output_quality.
inline constexpr int kQualityCropEdge = 512;

/// The figures and what they were measured on.
struct OutputQuality {
  QualityReport report;
  std::string measured_on;  ///< "whole output" or "centred WxH crop"
};

/// JSON: the report's keys (see QualityReport's to_json) plus "measured_on".
void to_json(nlohmann::json& j, const OutputQuality& quality);

/// measure_quality(exemplar, output) on the whole output when neither edge exceeds
/// `max_edge` (> 0), else on its centred crop of at most max_edge x max_edge. Runs in the
/// caller's TBB arena. Throws what measure_quality throws.
OutputQuality measure_output_quality(const OIIO::ImageBuf& exemplar, const OIIO::ImageBuf& output,
                                     int max_edge = kQualityCropEdge);

}  // namespace texgen::synthesis
