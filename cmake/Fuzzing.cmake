# The `fuzz` preset (TEXGEN_FUZZ): every target, libraries included, carries libFuzzer's
# coverage instrumentation and the address + undefined-behaviour sanitizers (any UB aborts,
# so libFuzzer reports it); the harnesses in tests/fuzz add libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TEXGEN_FUZZ needs clang (libFuzzer); configure with the `fuzz` preset")
endif()
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)
# The readers are what is fuzzed, not the SIMD noise kernels the preset harnesses call once
# per input: Highway's baseline target only, a fraction of the compile time.
add_compile_definitions(HWY_COMPILE_ONLY_STATIC=1)
