#pragma once
/// \file
/// Where texgen finds the data it ships (presets): `share/texgen`, found relative to the
/// running executable, so an installed or relocated texgen needs no source tree.

#include <filesystem>

namespace texgen::core {

/// The environment variable that overrides data_directory(): a folder laid out as
/// `share/texgen` is (`presets/solid`, `presets/reaction-diffusion`).
inline constexpr const char* kDataDirectoryVariable = "TEXGEN_DATA_DIR";

/// texgen's shipped data folder: $TEXGEN_DATA_DIR when set and non-empty, else
/// `<ancestor>/share/texgen` for the nearest ancestor of the running executable's folder
/// that holds one (the install prefix for `<prefix>/bin/texgen`; the build tree, where the
/// build copies the data, for build-tree binaries). Throws core::Error saying where it
/// looked and how to point texgen at the data.
std::filesystem::path data_directory();

/// data_directory() / `relative`, e.g. "presets/solid".
std::filesystem::path data_directory(const std::filesystem::path& relative);

}  // namespace texgen::core
