# libFuzzer harnesses, one per reader of outside data (TEXGEN_FUZZ, the `fuzz` preset):
# seed corpora in corpus/<harness>/, dictionaries in dict/, run by scripts/fuzz.sh.
find_package(TinyGLTF REQUIRED CONFIG)  # imported in surfaces/ only
add_custom_target(fuzzers)

# The harnesses link the readers' rooms, not whole libraries, so the fuzz build compiles the
# readers and what they call (not the renderer, the atlas, the solvers): a fraction of the
# release build. texgen_fuzz_objects(NAME SOURCES... LIBS <libs>) is such a room set.
function(texgen_fuzz_objects name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBS")
  list(TRANSFORM arg_SOURCES PREPEND "${PROJECT_SOURCE_DIR}/")
  file(GLOB sources CONFIGURE_DEPENDS ${arg_SOURCES})
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/surfaces/include
    ${PROJECT_SOURCE_DIR}/synthesis/include PRIVATE ${PROJECT_SOURCE_DIR}/surfaces/src
    ${PROJECT_SOURCE_DIR}/synthesis/src)
  target_link_libraries(${name} PUBLIC ${arg_LIBS} PRIVATE texgen_compile_options)
endfunction()

texgen_fuzz_objects(fuzz_mesh_io SOURCES surfaces/src/io/import*.cpp surfaces/src/io/gltf_*.cpp
  surfaces/src/io/openmesh_raw_importer.cpp surfaces/src/io/ply_header.cpp
  surfaces/src/mesh/surface_mesh.cpp surfaces/src/mesh/raw_mesh.cpp surfaces/src/mesh/polygon_*.cpp
  surfaces/src/mesh/face_geometry.cpp surfaces/src/mesh/library_messages.cpp
  surfaces/src/mesh/vertex_weld.cpp surfaces/src/mesh/info.cpp
  LIBS texgen::core OpenMeshCore OpenMeshTools glm::glm TinyGLTF::TinyGLTF Eigen3::Eigen TBB::tbb)
texgen_fuzz_objects(fuzz_lights SOURCES surfaces/src/preview/lights_json.cpp
  surfaces/src/preview/studio_lights.cpp LIBS texgen::core glm::glm)
texgen_fuzz_objects(fuzz_rd_system SOURCES surfaces/src/reaction_diffusion/system.cpp
  surfaces/src/reaction_diffusion/stability.cpp surfaces/src/reaction_diffusion/variation.cpp
  LIBS texgen::procedural texgen::core Eigen3::Eigen)
# Not the synthesis search itself (gcc-only target_clones + flatten; not a reader either).
texgen_fuzz_objects(fuzz_synthesis SOURCES synthesis/src/exemplar/*.cpp
  synthesis/src/plane/settings.cpp
  LIBS texgen::core TBB::tbb Eigen3::Eigen)

# The preset and --set harnesses link the whole of texgen::procedural. Its SIMD noise kernels
# are not readers (the harnesses evaluate a field at three points), and clang 14 spends over
# ten minutes on some of them under the sanitizers, and 22-120 s CPU each uninstrumented at
# -O1: they are built uninstrumented at -O0, about 1 s each.
file(GLOB noise_kernels "${PROJECT_SOURCE_DIR}/procedural/src/noise_kernels_*.cpp")
set_property(SOURCE ${noise_kernels} DIRECTORY "${PROJECT_SOURCE_DIR}/procedural" APPEND
  PROPERTY COMPILE_OPTIONS -fno-sanitize=all -O0)

# texgen_fuzzer(NAME SOURCE LIBS...): a harness executable, part of `fuzzers`.
function(texgen_fuzzer name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} texgen_compile_options)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${name})
endfunction()

foreach(format obj off ply stl gltf glb)
  texgen_fuzzer(mesh_${format}_fuzz mesh_fuzz.cpp fuzz_mesh_io)
  target_compile_definitions(mesh_${format}_fuzz PRIVATE TEXGEN_FUZZ_EXTENSION=".${format}")
endforeach()
texgen_fuzzer(light_fuzz light_fuzz.cpp fuzz_lights)
texgen_fuzzer(preset_fuzz preset_fuzz.cpp fuzz_rd_system)
texgen_fuzzer(set_fuzz set_fuzz.cpp fuzz_rd_system fuzz_synthesis)
# The CLI's `--set` parser is the one piece of the tools it needs.
target_sources(set_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tools/cli/parameter_overrides.cpp)
target_include_directories(set_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tools/cli)
texgen_fuzzer(manifest_fuzz manifest_fuzz.cpp texgen::core)
# `texgen batch` job lines: the CLI's job-line reader alone.
texgen_fuzzer(batch_fuzz batch_fuzz.cpp texgen::core nlohmann_json::nlohmann_json)
target_sources(batch_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tools/cli/batch_jobs.cpp)
target_include_directories(batch_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tools/cli)
# Environment maps (`preview --env`): the loader and the lat-long map, not the renderer.
texgen_fuzz_objects(fuzz_environment SOURCES surfaces/src/preview/environment_file.cpp
  surfaces/src/preview/maps.cpp surfaces/src/preview/mip.cpp LIBS texgen::core glm::glm)
foreach(format png exr)
  texgen_fuzzer(image_${format}_fuzz image_fuzz.cpp fuzz_synthesis)
  target_compile_definitions(image_${format}_fuzz PRIVATE TEXGEN_FUZZ_EXTENSION=".${format}")
  texgen_fuzzer(environment_${format}_fuzz environment_fuzz.cpp fuzz_environment)
  target_compile_definitions(environment_${format}_fuzz PRIVATE
    TEXGEN_FUZZ_EXTENSION=".${format}")
endforeach()
