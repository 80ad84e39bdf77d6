#pragma once
/// \file
/// Whether a file name read from an input (a glTF uri, a texture set manifest entry) stays
/// inside the folder of the file that names it, so an input cannot make texgen read files
/// elsewhere on the machine.

#include <string_view>

namespace texgen::core {

/// True when `relative` is a relative path that, normalised without touching the disk
/// (`a/../b` is `b`; symlinks are not followed), stays inside its folder: not empty, not
/// absolute, no root name, and not leading up and out with `..`.
bool stays_inside_folder(std::string_view relative);

}  // namespace texgen::core
