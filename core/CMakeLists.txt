# texgen::core — the few shared types: errors, progress, fields, texture sets, tile domain.
file(GLOB core_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(texgen_core ${core_sources})
add_library(texgen::core ALIAS texgen_core)
target_include_directories(texgen_core PUBLIC include)
target_link_libraries(texgen_core
  PUBLIC OpenImageIO::OpenImageIO glm::glm nlohmann_json::nlohmann_json
  PRIVATE TBB::tbb ZLIB::ZLIB texgen_isal texgen_compile_options)
# The per-value loops of the map writers (PNG filters, value encodings) are vectorised: -O3,
# and no trapping-math (so float selects may be if-converted). IEEE results are unchanged,
# so are the bytes (tests/core/map_encoding_test.cpp).
set_source_files_properties(src/png_filter.cpp src/map_encoding.cpp
                            PROPERTIES COMPILE_OPTIONS "-O3;-fno-trapping-math")
