#include "kernel/contact/force_engine_dispatch.hpp"
#include "kernel/contact/normal/hysteretic_linear_spring.hpp"

namespace demcal::contact {
std::unique_ptr<ForceEngine> make_hysteretic_linear_spring_engine(const System& s) {
  return with_tangential<normal::HystereticLinearSpring>(s);
}
}  // namespace demcal::contact
