# The `texgen` CLI: one thin file per subcommand (cli/), benchmarks (bench/).
file(GLOB cli_sources CONFIGURE_DEPENDS cli/*.cpp bench/*.cpp)
add_executable(texgen ${cli_sources})
target_include_directories(texgen PRIVATE cli bench)
target_link_libraries(texgen PRIVATE texgen::procedural texgen::core CLI11::CLI11 TBB::tbb
  hwy::hwy texgen_compile_options)
target_compile_definitions(texgen PRIVATE TEXGEN_VERSION="${PROJECT_VERSION}")
if(LIBNOISE_LIBRARY AND LIBNOISE_INCLUDE_DIR)
  target_include_directories(texgen SYSTEM PRIVATE ${LIBNOISE_INCLUDE_DIR})
  target_link_libraries(texgen PRIVATE ${LIBNOISE_LIBRARY})
  target_compile_definitions(texgen PRIVATE TEXGEN_HAVE_LIBNOISE=1)
endif()
target_link_libraries(texgen PRIVATE texgen::synthesis texgen::preview texgen::surfaces)
