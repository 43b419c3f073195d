#pragma once
// The cases of the stress suite, one function each (one file per case or pair of cases).
#include <cstdint>

#include "bench/stress_case.hpp"

namespace demcal::bench {

StressResult stress_stiff_particles(const StressOptions& options);   // stress_stiff.cpp
StressResult stress_fast_tool(const StressOptions& options);         // stress_tool.cpp
StressResult stress_polydisperse(const StressOptions& options);      // stress_polydisperse.cpp
StressResult stress_heavy_surcharge(const StressOptions& options);   // stress_surcharge.cpp
StressResult stress_jkr_pull_off(const StressOptions& options);      // stress_adhesion_edge.cpp
StressResult stress_bond_breakage(const StressOptions& options);     // stress_adhesion_edge.cpp
StressResult stress_step_0_9_hertz(const StressOptions& options);    // stress_critical_step.cpp
StressResult stress_step_1_5_hertz(const StressOptions& options);
StressResult stress_step_0_9_linear(const StressOptions& options);
StressResult stress_step_1_5_linear(const StressOptions& options);
StressResult stress_elastic_box(const StressOptions& options);       // stress_elastic_box.cpp

}  // namespace demcal::bench
