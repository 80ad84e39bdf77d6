#pragma once
/// \file
/// `texgen mesh [FILE] --texture solid:NAME ... -o DIR`: the options and the run of the
/// textured-mesh pipeline (surfaces/textured_mesh.hpp) on the `mesh` command itself.

#include <CLI/CLI.hpp>

#include "global_options.hpp"

namespace texgen::cli {

/// Adds the texturing options and callback to the `mesh` command.
void register_mesh_texture(CLI::App& mesh, const GlobalOptions& global);

}  // namespace texgen::cli
