#pragma once
// Which clone of the vectorised contact laws this CPU runs (kernel/contact/contact_loop.hpp compiles
// them with target_clones for x86-64-v4, x86-64-v3 and the default, and the loader picks one once, at
// program start, from the CPU's features).
#include <string>

namespace demcal::app {

// "x86-64-v3 (AVX2)", say. Asks the CPU the same questions the clones' resolver asks
// (__builtin_cpu_supports of the same ISA levels, in the same order), so it names the clone in use.
std::string simd_level();

}  // namespace demcal::app
