#pragma once
/// \file
/// Internal: which Highway targets the noise kernels are compiled for. Include before any
/// hwy header (the tests include it too, so they iterate over the same targets).
///
/// Kept: the baseline fallback (SCALAR with GCC < 12.3, where Highway marks EMU128 broken;
/// otherwise EMU128), SSE4, AVX2, AVX3. Dropped to keep builds quick: SSSE3 and AVX3_DL
/// (AVX3 already covers everything the kernels use).

#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS (HWY_SSSE3 | HWY_AVX3_DL)
#endif
