#pragma once
// The compiled contact loops, spread over kEngineShards translation units (force_engine_shard_<k>.cpp)
// so that the build compiles them in parallel: combination number c (normal fastest, then tangential,
// adhesion, rolling) is instantiated in shard c % kEngineShards. Include only from those files.
#include <memory>

#include "kernel/contact/contact_loop.hpp"
#include "kernel/contact/force_engine_shards.hpp"
#include "kernel/contact/models.hpp"

namespace demcal::contact {

template <class N, class T, class A, class R>
constexpr int combination_number() {
  return choice_of<N>().index +
         NormalModels::kSize *
             (choice_of<T>().index + TangentialModels::kSize *
                                         (choice_of<A>().index + AdhesionModels::kSize * choice_of<R>().index));
}

template <int Shard>
std::unique_ptr<ForceEngine> make_engine_in_shard(const System& s) {
  using Engine = std::unique_ptr<ForceEngine>;
  return visit_model(s.model.normal, [&]<class N>() {
    return visit_model(s.model.tangential, [&]<class T>() {
      return visit_model(s.model.adhesion, [&]<class A>() {
        return visit_model(s.model.rolling, [&]<class R>() -> Engine {
          if constexpr (valid_combination<N, T, A, R>() && combination_number<N, T, A, R>() % kEngineShards == Shard)
            return std::make_unique<ContactLoop<N, T, A, R>>(s);
          else
            return nullptr;
        });
      });
    });
  });
}

}  // namespace demcal::contact
