// Mesh import (surfaces::import_mesh: the reader chosen by extension, then the OpenMesh
// surface built from it) on arbitrary bytes. Built once per format: TEXGEN_FUZZ_EXTENSION
// (".obj", ".off", ".ply", ".stl", ".gltf", ".glb") names the scratch file.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "texgen/surfaces/io/import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = texgen::fuzz::write_input(data, size, "input" TEXGEN_FUZZ_EXTENSION);
  texgen::fuzz::expect_success_or_error([&] { (void)texgen::surfaces::import_mesh(path); });
  return 0;
}
