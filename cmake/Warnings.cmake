# Warnings on for our own targets; determinism flags for every target that computes values.
add_library(texgen_compile_options INTERFACE)
target_compile_options(texgen_compile_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wnull-dereference -Wdouble-promotion -Wimplicit-fallthrough
  # Bit-identical results whatever the SIMD level: no contraction of a*b+c into FMA,
  # and never -ffast-math.
  -ffp-contract=off -fno-fast-math)
if(TEXGEN_WERROR)
  target_compile_options(texgen_compile_options INTERFACE -Werror)
endif()
