# One test executable per library folder, mirroring the headers; CLI tests run the binary.
find_package(GTest REQUIRED)
include(GoogleTest)

set(TEXGEN_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data")

# texgen_test_suite(NAME DIR LIBS...): every *_test.cpp under DIR (its rooms included).
function(texgen_test_suite name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_include_directories(${name} PRIVATE ${dir})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main texgen_compile_options)
  target_compile_definitions(${name} PRIVATE
    TEXGEN_EXE="$<TARGET_FILE:texgen>"
    TEXGEN_SHARED_DATA="${TEXGEN_SHARED_DATA}"
    TEXGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

texgen_test_suite(core_tests core texgen::core TBB::tbb)
texgen_test_suite(procedural_tests procedural texgen::procedural texgen::core hwy::hwy TBB::tbb)
texgen_test_suite(surfaces_tests surfaces texgen::surfaces texgen::procedural texgen::core TBB::tbb)
texgen_test_suite(synthesis_tests synthesis texgen::synthesis texgen::surfaces texgen::core TBB::tbb)
# The quality report's yardstick, texmetrics (../shared/tools, outside the repository): built
# as it is (not with the project's warnings) when present, for the agreement test.
set(TEXMETRICS_SOURCE "${PROJECT_SOURCE_DIR}/../shared/tools/texmetrics.cpp")
if(TARGET synthesis_tests AND EXISTS "${TEXMETRICS_SOURCE}")
  find_package(OpenMP)
  add_executable(texmetrics "${TEXMETRICS_SOURCE}")
  set_target_properties(texmetrics PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
  target_compile_options(texmetrics PRIVATE -O3)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(texmetrics PRIVATE OpenMP::OpenMP_CXX)
  endif()
  target_compile_definitions(synthesis_tests PRIVATE TEXMETRICS_EXE="$<TARGET_FILE:texmetrics>")
  add_dependencies(synthesis_tests texmetrics)
endif()
texgen_test_suite(preview_tests preview texgen::preview texgen::surfaces texgen::core TBB::tbb)
texgen_test_suite(cli_tests cli texgen::core)
if(TARGET cli_tests)
  add_dependencies(cli_tests texgen)
endif()

# The core tests also check core's internal encoders (core/src/*.hpp).
if(TARGET core_tests)
  target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
  target_link_libraries(core_tests PRIVATE ZLIB::ZLIB)
endif()
