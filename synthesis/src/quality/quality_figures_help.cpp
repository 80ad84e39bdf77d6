#include <string>

#include "texgen/synthesis/quality/quality_report.hpp"

namespace texgen::synthesis {

std::string describe_quality_figures() {
  return "k                 patch side in pixels: the figures compare the k x k RGB patches\n"
         "coherence         mean MSE of each output patch to its nearest exemplar patch; lower "
         "is better\n"
         "completeness      mean MSE of each exemplar patch to its nearest output patch; lower "
         "is better\n"
         "copy_frac_16      share of output patches in verbatim copies (>= 256 patches); lower is "
         "better\n"
         "max_copy          largest copy region (one NN offset) as a share of output patches; "
         "lower is better\n"
         "mean_copy_region  mean area (patches) of the copy region holding an output patch; "
         "lower is better\n"
         "usage_entropy     evenness of exemplar-patch use by the output (1 = uniform); higher "
         "is better\n"
         "unused            share of exemplar patches nearest to no output patch; lower is "
         "better\n"
         "hist_w1           mean R, G, B histogram Wasserstein-1 distance ([0,1] units); lower "
         "is better\n"
         "spec_dist         RMS gap of radial log10 luminance power spectra (decades); lower is "
         "better\n";
}

}  // namespace texgen::synthesis
