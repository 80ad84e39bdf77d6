#pragma once
// Shared helpers for the surfaces tests: where test data lives, a scratch directory, and an
// independent (OpenMesh-based) boundary loop count to check the inspector against.

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <string>

#include "texgen/surfaces/surface_mesh.hpp"

namespace texgen::surfaces::testing {

/// tests/surfaces/data in the source tree.
inline std::filesystem::path data_dir() {
  return std::filesystem::path(TEXGEN_SOURCE_DIR) / "tests" / "surfaces" / "data";
}

/// ../shared/data/meshes beside the checkout (may be absent on a fresh clone).
inline std::filesystem::path shared_meshes_dir() {
  return std::filesystem::path(TEXGEN_SHARED_DATA) / "meshes";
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
