#include "kernel/sim/step_cap.hpp"

#include <atomic>

namespace demcal {

namespace {
std::atomic<std::int64_t> g_cap{0};
std::atomic<bool> g_reached{false};
}  // namespace

void set_step_cap(std::int64_t steps) { g_cap = steps > 0 ? steps : 0; }
std::int64_t step_cap() { return g_cap.load(std::memory_order_relaxed); }
bool step_cap_reached() { return g_reached.load(); }
void note_step_cap_reached() { g_reached = true; }

}  // namespace demcal
