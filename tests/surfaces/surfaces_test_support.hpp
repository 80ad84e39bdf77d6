#pragma once
// Shared helpers for the surfaces tests: where test data lives, a scratch directory, and an
// independent (OpenMesh-based) boundary loop count to check the inspector against.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <string>

#include <OpenImageIO/imagebufalgo.h>

#include "texgen/core/texture_set.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces::testing {

/// tests/surfaces/data in the source tree.
inline std::filesystem::path data_dir() {
  return std::filesystem::path(TEXGEN_SOURCE_DIR) / "tests" / "surfaces" / "data";
}

/// ../shared/data/meshes beside the checkout (may be absent on a fresh clone).
inline std::filesystem::path shared_meshes_dir() {
  return std::filesystem::path(TEXGEN_SHARED_DATA) / "meshes";
}

/// Every mesh file of ../shared/data/meshes, for tests that run on all of them
/// (uv_atlas_shared_test.cpp fails when a new file appears without an atlas test).
inline constexpr const char* kSharedMeshFiles[] = {
    "blobby_3cc.off", "cow.obj",        "degtri_sliding.off",   "elephant-with-holes.off",
    "fandisk.off",    "knot1.off",      "mesh_with_border.off", "sphere.off",
    "spot.obj",       "spot_quads.obj", "stanford-bunny.obj",   "suzanne.obj"};

/// A gtest parameter name for a file name: "stanford-bunny.obj" -> "stanford_bunny_obj".
inline std::string file_param_name(const ::testing::TestParamInfo<const char*>& info) {
  std::string name = info.param;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

/// A `size`^2 texture set of one colour, height 0 and flat normals (amplitude 0.05).
inline core::TextureSet flat_texture_set(const std::string& name, int size) {
  core::TextureSet set;
  set.name = name;
  set.basecolor = OIIO::ImageBuf(OIIO::ImageSpec(size, size, 3, OIIO::TypeDesc::FLOAT));
  set.height = OIIO::ImageBuf(OIIO::ImageSpec(size, size, 1, OIIO::TypeDesc::FLOAT));
  set.normal = OIIO::ImageBuf(OIIO::ImageSpec(size, size, 3, OIIO::TypeDesc::FLOAT));
  const float colour[3] = {0.7f, 0.4f, 0.2f};
  const float height[1] = {0.0f};
  const float normal[3] = {0.0f, 0.0f, 1.0f};
  OIIO::ImageBufAlgo::fill(set.basecolor, colour);
  OIIO::ImageBufAlgo::fill(set.height, height);
  OIIO::ImageBufAlgo::fill(set.normal, normal);
  set.height_amplitude = 0.05f;
  return set;
}

/// A fresh directory for one test, removed when the object goes.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("texgen_surfaces_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// Boundary loops of a TriMesh counted by walking OpenMesh's boundary halfedges.
inline std::size_t openmesh_boundary_loops(const TriMesh& mesh) {
  std::vector<bool> seen(mesh.n_halfedges(), false);
  std::size_t loops = 0;
  for (const auto heh : mesh.halfedges()) {
    if (!mesh.is_boundary(heh) || seen[static_cast<std::size_t>(heh.idx())]) continue;
    ++loops;
    auto h = heh;
    do {
      seen[static_cast<std::size_t>(h.idx())] = true;
      h = mesh.next_halfedge_handle(h);
    } while (h != heh);
  }
  return loops;
}

}  // namespace texgen::surfaces::testing
