# Every third-party dependency comes from a Debian 12 package (see scripts/setup.sh).

find_package(OpenImageIO REQUIRED CONFIG)
# Debian 12's OpenImageIO target lists /usr/include/opencv4 as an include directory even
# when OpenCV is not installed; drop that entry so configure does not fail.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    list(FILTER dirs EXCLUDE REGEX "opencv4")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${dirs}")
  endif()
endforeach()

find_package(glm REQUIRED CONFIG)
find_package(TBB REQUIRED CONFIG)
find_package(Eigen3 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED CONFIG)
find_package(hwy REQUIRED CONFIG)
find_package(OpenMesh REQUIRED CONFIG) # Debian's config ships no version file
find_package(embree 3 REQUIRED CONFIG) # target is plain `embree`
find_package(Threads REQUIRED)

# libnoise is only a benchmark peer; Debian ships neither a CMake config nor a .pc file.
find_library(LIBNOISE_LIBRARY NAMES noise)
find_path(LIBNOISE_INCLUDE_DIR NAMES libnoise/noise.h)

# Texture set files: zlib (CRC-32, Adler-32, the slow deflate levels) and ISA-L's igzip
# (Debian libisal-dev; the fast deflate levels). ISA-L ships no CMake config.
find_package(ZLIB REQUIRED)
find_library(ISAL_LIBRARY NAMES isal REQUIRED)
find_path(ISAL_INCLUDE_DIR NAMES isa-l/igzip_lib.h REQUIRED)
add_library(texgen_isal INTERFACE)
target_include_directories(texgen_isal SYSTEM INTERFACE ${ISAL_INCLUDE_DIR})
target_link_libraries(texgen_isal INTERFACE ${ISAL_LIBRARY})
