#pragma once
// Internal: the Highway targets the reaction-diffusion kernels are compiled for (as the noise
// kernels': the baseline, SSE4, AVX2, AVX3). Include before any hwy header.

#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS (HWY_SSSE3 | HWY_AVX3_DL)
#endif
