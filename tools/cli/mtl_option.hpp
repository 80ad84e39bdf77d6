#pragma once
/// \file
/// `--mtl FLAVOUR`, shared by the commands that write a textured OBJ (`texgen mesh`,
/// `texgen rd --mesh`): which MTL keys name the maps (surfaces::MtlFlavour).

#include <string>

#include <CLI/CLI.hpp>

namespace texgen::cli {

/// Adds `--mtl FLAVOUR` to `command`, stored as text in `flavour` (the caller parses it with
/// surfaces::parse_mtl_flavour() before writing anything); its default is `flavour`'s value.
void add_mtl_option(CLI::App& command, std::string& flavour);

}  // namespace texgen::cli
