#pragma once
/// \file
/// The options that choose a solid texture (pattern, --preset, --seed, --set), shared by
/// `texgen solid` (baked over a tile) and `texgen mesh --texture solid:NAME` (baked on a
/// mesh), and their resolution into a field.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "texgen/core/field.hpp"
#include "texgen/procedural/solid.hpp"

namespace texgen::cli {

/// What the command line said about the solid texture.
struct SolidFieldRequest {
  std::string pattern;                   ///< may be empty when the preset names it
  std::string seed;                      ///< decimal 0..2^64-1, empty = from the preset or 0
  std::string preset;                    ///< file path or shipped preset name, may be empty
  std::vector<std::string> assignments;  ///< --set key=value, in order
};

/// Adds --seed, --preset and --set to `command` (the pattern is the caller's business: a
/// positional for `solid`, part of --texture for `mesh`).
void add_solid_field_options(CLI::App& command, SolidFieldRequest& request);

/// The resolved choice: everything a manifest records, and the field.
struct SolidFieldChoice {
  std::string pattern;
  std::uint64_t seed = 0;
  nlohmann::json parameters;  ///< preset parameters with the --set overrides applied
  std::optional<procedural::SolidPreset> preset;
  std::unique_ptr<core::Field> field;
  double setup_ms = 0.0;  ///< time to plan the field
};

/// Loads the preset, checks that it agrees with the pattern, parses the seed and the
/// overrides and makes the field with `tile_period` (object units, 0 = not periodic).
/// `command` names the subcommand in messages. Throws core::Error on any bad value.
SolidFieldChoice resolve_solid_field(const SolidFieldRequest& request, double tile_period,
                                     const std::string& command);

}  // namespace texgen::cli
