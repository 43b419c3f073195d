#include "kernel/contact/force_engine_shard.hpp"

namespace demcal::contact {
template std::unique_ptr<ForceEngine> make_engine_in_shard<1>(const System& s);
}  // namespace demcal::contact
