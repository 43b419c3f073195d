#include "kernel/contact/force_engine_dispatch.hpp"
#include "kernel/contact/normal/linear_spring_dashpot.hpp"

namespace demcal::contact {
std::unique_ptr<ForceEngine> make_linear_spring_dashpot_engine(const System& s) {
  return with_tangential<normal::LinearSpringDashpot>(s);
}
}  // namespace demcal::contact
