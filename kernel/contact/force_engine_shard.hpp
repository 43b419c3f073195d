#pragma once
// The compiled contact loops, spread over kEngineShards translation units (force_engine_shard_<k>.cpp)
// so that the build compiles them in parallel: combination number c (normal fastest, then tangential,
// adhesion, rolling) is instantiated in shard c % kEngineShards. Include only from those files.
#include <memory>

#include "kernel/contact/contact_loop.hpp"
#include "kernel/contact/force_engine_shards.hpp"
#include "kernel/contact/models.hpp"

namespace demcal::contact {

template <int Shard>
std::unique_ptr<ForceEngine> make_engine_in_shard(const System& s) {
  using Engine = std::unique_ptr<ForceEngine>;
  return visit_model(s.model.normal, [&]<class N>() {
    return visit_model(s.model.tangential, [&]<class T>() {
      return visit_model(s.model.adhesion, [&]<class A>() {
        return visit_model(s.model.rolling, [&]<class R>() -> Engine {
          constexpr bool here = combination_number(combination<N, T, A, R>()) % kEngineShards == Shard;
          if constexpr (valid_combination<N, T, A, R>() && here)
            return std::make_unique<ContactLoop<N, T, A, R>>(s);
          else
            return nullptr;
        });
      });
    });
  });
}

}  // namespace demcal::contact
