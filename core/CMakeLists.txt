# texgen::core — the few shared types: errors, progress, fields, texture sets, tile domain.
file(GLOB core_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(texgen_core ${core_sources})
add_library(texgen::core ALIAS texgen_core)
target_include_directories(texgen_core PUBLIC include)
target_link_libraries(texgen_core
  PUBLIC OpenImageIO::OpenImageIO glm::glm nlohmann_json::nlohmann_json
  PRIVATE TBB::tbb texgen_compile_options)
