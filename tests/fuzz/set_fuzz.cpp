// `--set key=value` values as the CLI reads them (cli::parse_assignments, apply_overrides,
// parse_seed), then checked by what they configure. The input is lines: the first names the
// generator (a solid pattern, a reaction-diffusion system, or "synth..." for synthesis
// settings), the second is the --seed text, every further line one --set assignment.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "parameter_overrides.hpp"
#include "parameters_support.hpp"
#include "texgen/synthesis/plane/settings.hpp"

namespace {

std::vector<std::string> split_lines(std::string_view text) {
  std::vector<std::string> lines;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    lines.emplace_back(text.substr(0, end));
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
  }
  return lines;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> lines =
      split_lines(std::string_view(reinterpret_cast<const char*>(data), size));
  const std::string name = lines.empty() ? "" : lines[0];
  const std::string seed_text = lines.size() < 2 ? "" : lines[1];
  const std::vector<std::string> assignments(lines.begin() + std::min<std::size_t>(2, lines.size()),
                                             lines.end());
  namespace cli = texgen::cli;
  texgen::fuzz::expect_success_or_error([&] {
    const std::uint64_t seed = cli::parse_seed(seed_text, 1);
    const nlohmann::json values = cli::parse_assignments(assignments);
    if (name.starts_with("synth")) {
      (void)texgen::synthesis::apply_settings({}, values);
      return;
    }
    texgen::fuzz::build_generator(name, cli::apply_overrides(nlohmann::json::object(), values),
                                  seed, seed % 2 == 1);
  });
  return 0;
}
