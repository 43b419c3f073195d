#include "kernel/contact/force_engine.hpp"

#include <stdexcept>

#include "kernel/common/parallel.hpp"
#include "kernel/contact/force_engine_shards.hpp"
#include "kernel/contact/models.hpp"
#include "kernel/contact/registry.hpp"

namespace demcal::contact {

static_assert(kEngineShards == 4, "list one make_engine_in_shard<k> per shard below");

void set_weight_loads(System& s) {
  ParticleStore& P = s.particles;
  const Vec3 g = s.settings.gravity;
  parallel_for(P.size(), [&](int i) { set_weight_load(P, i, g); }, particle_parts(s));
}

std::unique_ptr<ForceEngine> make_force_engine(const System& s) {
  const std::string why = invalid_combination_reason(s.model);
  if (!why.empty()) throw std::invalid_argument(why);
  using Make = std::unique_ptr<ForceEngine> (*)(const System&);
  static constexpr Make shards[kEngineShards] = {&make_engine_in_shard<0>, &make_engine_in_shard<1>,
                                                 &make_engine_in_shard<2>, &make_engine_in_shard<3>};
  std::unique_ptr<ForceEngine> engine = shards[combination_number(s.model) % kEngineShards](s);
  if (!engine) throw std::logic_error("no compiled contact loop for a combination the registry accepts");
  return engine;
}

}  // namespace demcal::contact
