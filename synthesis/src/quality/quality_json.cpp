#include <nlohmann/json.hpp>

#include "texgen/synthesis/quality/quality_report.hpp"

namespace texgen::synthesis {

void to_json(nlohmann::json& j, const QualityReport& report) {
  j = nlohmann::json{{"k", report.patch},
                     {"coherence", report.coherence},
                     {"completeness", report.completeness},
                     {"copy_frac_16", report.copy_fraction},
                     {"max_copy", report.max_copy},
                     {"mean_copy_region", report.mean_copy_region},
                     {"usage_entropy", report.usage_entropy},
                     {"unused", report.unused},
                     {"hist_w1", report.hist_w1},
                     {"spec_dist", report.spectrum_distance}};
}

}  // namespace texgen::synthesis
