#pragma once
// Flush-to-zero / denormals-are-zero for the duration of one render task, restored after,
// so denormal slow paths never hit the tracer and every task computes under the same mode.

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace texgen::surfaces::render_detail {

class FlushDenormalsScope {
 public:
#if defined(__SSE2__)
  FlushDenormalsScope() : saved_(_mm_getcsr()) {
    _mm_setcsr(saved_ | kFtz | kDaz);
  }
  ~FlushDenormalsScope() {
    _mm_setcsr(saved_);
  }
#else
  FlushDenormalsScope() = default;
#endif
  FlushDenormalsScope(const FlushDenormalsScope&) = delete;
  FlushDenormalsScope& operator=(const FlushDenormalsScope&) = delete;

 private:
#if defined(__SSE2__)
  static constexpr unsigned kFtz = 0x8000u;  // MXCSR bit 15
  static constexpr unsigned kDaz = 0x0040u;  // MXCSR bit 6
  unsigned saved_;
#endif
};

}  // namespace texgen::surfaces::render_detail
