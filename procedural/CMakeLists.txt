# texgen::procedural — noise bases, fractals, warps, solid textures, colour ramps.
file(GLOB procedural_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(texgen_procedural ${procedural_sources})
add_library(texgen::procedural ALIAS texgen_procedural)
target_include_directories(texgen_procedural PUBLIC include PRIVATE src)
target_link_libraries(texgen_procedural
  PUBLIC texgen::core glm::glm nlohmann_json::nlohmann_json
  PRIVATE hwy::hwy TBB::tbb texgen_compile_options)
# Presets ship beside the sources; the CLI finds them by name.
target_compile_definitions(texgen_procedural PRIVATE
  TEXGEN_PRESET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/presets")
