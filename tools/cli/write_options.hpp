#pragma once
/// \file
/// --png-compression and --exr-compression: how the commands that write texture sets
/// compress them (core::TextureSetWriteOptions).

#include <CLI/CLI.hpp>

#include "texgen/core/texture_set.hpp"

namespace texgen::cli {

/// Adds --png-compression LEVEL (0..9, default core's) and --exr-compression NAME to
/// `command`, filling `options`; the values are checked by core::check_write_options when
/// the command runs (one clear line naming the option and its valid values).
void add_write_options(CLI::App& command, core::TextureSetWriteOptions& options);

}  // namespace texgen::cli
