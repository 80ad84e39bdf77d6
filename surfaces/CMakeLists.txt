# texgen::surfaces — meshes (OpenMesh): import, inspection, repair, generators.
find_package(TinyGLTF REQUIRED CONFIG)  # Debian libtinygltf-dev

file(GLOB surfaces_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(texgen_surfaces ${surfaces_sources})
add_library(texgen::surfaces ALIAS texgen_surfaces)
target_include_directories(texgen_surfaces PUBLIC include PRIVATE src)
# TinyGLTF is PUBLIC so tests (and later exporters) can write glTF fixtures with it.
target_link_libraries(texgen_surfaces
  PUBLIC texgen::procedural texgen::core OpenMeshCore glm::glm TinyGLTF::TinyGLTF
  PRIVATE Eigen3::Eigen TBB::tbb embree texgen_compile_options)
