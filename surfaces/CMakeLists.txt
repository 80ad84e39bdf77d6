# texgen::surfaces — meshes (OpenMesh): import/export, inspection, repair, generators (mesh/,
# io/), the uv atlas (atlas/), baking a field into it (bake/), displacement (displacement/),
# mesh in -> textured mesh out (texturing/), closest-point queries (closest_point/, Embree's
# BVH, linked privately), isotropic remeshing to a target edge length (remesh/), the cotangent
# Laplacian (laplacian/), smooth N-fold tangent direction fields (direction_field/) and
# reaction-diffusion on grids and surfaces (reaction_diffusion/).
# texgen::preview — the Phong preview renderer (Embree), a target of its own (preview/), so
# what makes textures does not carry the renderer.
find_package(TinyGLTF REQUIRED CONFIG)  # Debian libtinygltf-dev

set(surfaces_rooms mesh io atlas bake displacement texturing closest_point remesh laplacian
  direction_field
  reaction_diffusion)
list(TRANSFORM surfaces_rooms APPEND "/*.cpp" OUTPUT_VARIABLE surfaces_globs)
list(TRANSFORM surfaces_globs PREPEND "src/")
file(GLOB surfaces_sources CONFIGURE_DEPENDS ${surfaces_globs})
add_library(texgen_surfaces ${surfaces_sources})
add_library(texgen::surfaces ALIAS texgen_surfaces)
target_include_directories(texgen_surfaces PUBLIC include PRIVATE src)
# TinyGLTF is PUBLIC so tests (and later exporters) can write glTF fixtures with it.
target_link_libraries(texgen_surfaces
  PUBLIC texgen::procedural texgen::core OpenMeshCore glm::glm TinyGLTF::TinyGLTF
  PUBLIC Eigen3::Eigen
  PRIVATE TBB::tbb embree OpenMeshTools hwy::hwy texgen_compile_options)

file(GLOB preview_sources CONFIGURE_DEPENDS src/preview/*.cpp src/preview/projection/*.cpp)
add_library(texgen_preview ${preview_sources})
add_library(texgen::preview ALIAS texgen_preview)
target_include_directories(texgen_preview PUBLIC include PRIVATE src)
target_link_libraries(texgen_preview
  PUBLIC texgen::surfaces texgen::core
  PRIVATE TBB::tbb embree texgen_compile_options)
