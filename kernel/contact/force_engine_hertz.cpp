#include "kernel/contact/force_engine_dispatch.hpp"

namespace demcal::contact {
std::unique_ptr<ForceEngine> make_hertz_engine(const System& s) { return with_tangential<normal::Hertz>(s); }
}  // namespace demcal::contact
