cmake_minimum_required(VERSION 3.25)
project(texgen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TEXGEN_BUILD_TESTS "Build the unit and CLI tests" ON)
option(TEXGEN_WERROR "Treat warnings as errors" OFF)
# libFuzzer harnesses of the readers of outside data (tests/fuzz; needs clang, see the `fuzz`
# preset): every target is built with ASan + UBSan and libFuzzer's coverage instrumentation.
option(TEXGEN_FUZZ "Build the fuzzing harnesses (clang only)" OFF)

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)
if(TEXGEN_FUZZ)
  include(cmake/Fuzzing.cmake)
endif()

add_subdirectory(core)
add_subdirectory(procedural)
add_subdirectory(surfaces)
add_subdirectory(synthesis)
add_subdirectory(tools)
include(cmake/Install.cmake)

if(TEXGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TEXGEN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
