# Shipped data and install rules. texgen finds its data as `share/texgen` above its
# executable (core::data_directory), so the build copies the data to
# <build>/share/texgen for build-tree binaries and `cmake --install` puts it in
# <prefix>/share/texgen beside <prefix>/bin/texgen. CPack makes a .deb of the install.
include(GNUInstallDirs)

set(TEXGEN_DATA_SOURCES
  "procedural/presets|presets/solid"
  "surfaces/presets/reaction-diffusion|presets/reaction-diffusion")

set(data_outputs)
foreach(entry ${TEXGEN_DATA_SOURCES})
  string(REPLACE "|" ";" pair "${entry}")
  list(GET pair 0 source)
  list(GET pair 1 destination)
  file(GLOB files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/${source}/*.json")
  foreach(file ${files})
    get_filename_component(file_name "${file}" NAME)
    set(output "${PROJECT_BINARY_DIR}/share/texgen/${destination}/${file_name}")
    add_custom_command(OUTPUT "${output}"
      COMMAND ${CMAKE_COMMAND} -E copy_if_different "${file}" "${output}"
      DEPENDS "${file}" VERBATIM)
    list(APPEND data_outputs "${output}")
  endforeach()
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/${source}/"
    DESTINATION "${CMAKE_INSTALL_DATADIR}/texgen/${destination}"
    COMPONENT runtime FILES_MATCHING PATTERN "*.json")
endforeach()
add_custom_target(texgen_data ALL DEPENDS ${data_outputs})

install(TARGETS texgen RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)

set(CPACK_PACKAGE_NAME texgen)
set(CPACK_PACKAGE_VENDOR "texgen")
set(CPACK_PACKAGE_CONTACT "texgen developers <texgen@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Procedural and synthesized texture sets (colour, height, normal, displacement maps)")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # texgen_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# The runtime dependencies are the Debian packages of the shared libraries texgen links
# (dpkg-shlibdeps, from dpkg-dev, part of build-essential).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "povray")
set(CPACK_STRIP_FILES ON)
include(CPack)
# Any binary that links the presets' readers finds them in the build tree once built.
add_dependencies(texgen_procedural texgen_data)
