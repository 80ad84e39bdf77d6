#include "texgen/synthesis/quality/output_quality.hpp"

#include <algorithm>

#include <OpenImageIO/imagebufalgo.h>
#include <nlohmann/json.hpp>

namespace texgen::synthesis {

void to_json(nlohmann::json& j, const OutputQuality& quality) {
  j = quality.report;
  j["measured_on"] = quality.measured_on;
}

OutputQuality measure_output_quality(const OIIO::ImageBuf& exemplar, const OIIO::ImageBuf& output,
                                     int max_edge) {
  const int w = output.spec().width, h = output.spec().height;
  OutputQuality quality;
  if (w <= max_edge && h <= max_edge) {
    quality.report = measure_quality(exemplar, output);
    quality.measured_on = "whole output";
    return quality;
  }
  const int cw = std::min(w, max_edge), ch = std::min(h, max_edge);
  const OIIO::ROI roi((w - cw) / 2, (w - cw) / 2 + cw, (h - ch) / 2, (h - ch) / 2 + ch, 0, 1, 0,
                      output.spec().nchannels);
  quality.report = measure_quality(exemplar, OIIO::ImageBufAlgo::cut(output, roi));
  quality.measured_on = "centred " + std::to_string(cw) + "x" + std::to_string(ch) + " crop";
  return quality;
}

}  // namespace texgen::synthesis
