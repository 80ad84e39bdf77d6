# texgen::procedural — noise bases, fractals, warps, solid textures, colour ramps.
file(GLOB procedural_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(texgen_procedural ${procedural_sources})
add_library(texgen::procedural ALIAS texgen_procedural)
target_include_directories(texgen_procedural PUBLIC include PRIVATE src)
target_link_libraries(texgen_procedural
  PUBLIC texgen::core glm::glm nlohmann_json::nlohmann_json
  PRIVATE hwy::hwy TBB::tbb texgen_compile_options)
# The gradient kernels at -O3 in optimised builds (same bits: no fast-math, no contraction):
# +10% on `texgen bench noise` batch figures, measured against -O2 in the same session.
set_source_files_properties(src/noise_kernels_gradient.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug,Fuzz>>:-O3>")
