# texgen::synthesis — example-based texture synthesis (Turk 2001 and successors): the
# exemplar and its companion maps (exemplar/), the per-pixel quality report (quality/),
# synthesis in the plane to an exemplar-coordinate map (plane/) and the field that carries
# a coordinate map through the tile and atlas bakes (transfer/).
set(synthesis_rooms exemplar quality plane surface transfer)
list(TRANSFORM synthesis_rooms APPEND "/*.cpp" OUTPUT_VARIABLE synthesis_globs)
list(TRANSFORM synthesis_globs PREPEND "src/")
file(GLOB synthesis_sources CONFIGURE_DEPENDS ${synthesis_globs})
add_library(texgen_synthesis ${synthesis_sources})
add_library(texgen::synthesis ALIAS texgen_synthesis)
target_include_directories(texgen_synthesis PUBLIC include PRIVATE src)
target_link_libraries(texgen_synthesis
  PUBLIC texgen::surfaces texgen::core OpenImageIO::OpenImageIO glm::glm
  PRIVATE TBB::tbb Eigen3::Eigen texgen_compile_options)
