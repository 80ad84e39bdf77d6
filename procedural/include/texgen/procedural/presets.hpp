#pragma once
/// \file
/// Preset files shared by every generator: `{"pattern": "<name>", "seed": N (optional),
/// "parameters": {...}}`, kept as `<stem>.json` in a generator's shipped folder and found by
/// file path or by stem.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace texgen::procedural {

/// One preset: what it makes and with which parameters.
struct Preset {
  std::string pattern;                                   ///< pattern or system name
  std::optional<std::uint64_t> seed;                     ///< seed stored in the preset, if any
  nlohmann::json parameters = nlohmann::json::object();  ///< its parameters
};

/// Checks the preset form (not the parameters: the generator does). `context` names the
/// source in errors. Throws core::Error.
Preset parse_preset(const nlohmann::json& preset, const std::string& context);

/// File stems of the `.json` files in `folder`, sorted (empty when it does not exist).
std::vector<std::string> preset_names(const std::filesystem::path& folder);

/// Loads `name_or_path`: an existing file path, or else the stem of a preset in `folder`
/// (".json" optional). Throws core::Error for an unreadable file, invalid JSON or form, or
/// an unknown name (listing the presets in `folder`).
Preset load_preset(const std::string& name_or_path, const std::filesystem::path& folder);

}  // namespace texgen::procedural
