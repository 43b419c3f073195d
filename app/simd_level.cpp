#include "app/simd_level.hpp"

namespace demcal::app {

std::string simd_level() {
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("x86-64-v4")) return "x86-64-v4 (AVX-512)";
  if (__builtin_cpu_supports("x86-64-v3")) return "x86-64-v3 (AVX2)";
#if defined(__AVX2__)
  return "default clone, built with AVX2 enabled (-march)";
#else
  return "default clone (x86-64 baseline, SSE2)";
#endif
#else
  return "default (no target clones on this architecture)";
#endif
}

}  // namespace demcal::app
