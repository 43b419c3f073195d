#pragma once
// The entry points of the compiled-loop shards (force_engine_shard.hpp): each returns the engine of
// s.model when its combination was compiled in that shard, nullptr otherwise.
#include <memory>

#include "kernel/contact/force_engine.hpp"

namespace demcal::contact {

inline constexpr int kEngineShards = 4;

template <int Shard>
std::unique_ptr<ForceEngine> make_engine_in_shard(const System& s);

}  // namespace demcal::contact
