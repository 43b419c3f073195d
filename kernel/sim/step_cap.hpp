#pragma once
// A process-wide cap on the steps of every Simulation (`demcal simulate --max-steps N`): a scene that
// reads as valid but would run for hours is cut short after N steps of each of its simulations (bed
// pouring, settling and the test itself each count from their own start), so checking a file's
// behaviour (the input fuzzer, a user trying a new scene) takes seconds. Off (0) by default.
#include <cstdint>

namespace demcal {

// 0: no cap.
void set_step_cap(std::int64_t steps);
std::int64_t step_cap();
// True once any simulation in this process stopped at the cap.
bool step_cap_reached();
void note_step_cap_reached();

}  // namespace demcal
