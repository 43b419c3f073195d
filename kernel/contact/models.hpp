#pragma once
// The sub-models of each slot, one line each. Everything else about a model is in its header
// (sub_model.hpp says what a header declares). Order: the first is the slot's default, and the order is
// the one of `demcal models` and of the combinations a study expands "all" into.
#include <tuple>
#include <type_traits>

#include "kernel/contact/adhesion/bonded.hpp"
#include "kernel/contact/adhesion/capillary.hpp"
#include "kernel/contact/adhesion/constant.hpp"
#include "kernel/contact/adhesion/jkr.hpp"
#include "kernel/contact/adhesion/linear_cohesion.hpp"
#include "kernel/contact/adhesion/none.hpp"
#include "kernel/contact/model_choice.hpp"
#include "kernel/contact/normal/hertz.hpp"
#include "kernel/contact/normal/hysteretic_linear_spring.hpp"
#include "kernel/contact/normal/linear_spring_dashpot.hpp"
#include "kernel/contact/rolling/constant_torque.hpp"
#include "kernel/contact/rolling/epsd.hpp"
#include "kernel/contact/rolling/none.hpp"
#include "kernel/contact/tangential/coulomb.hpp"
#include "kernel/contact/tangential/linear_spring_coulomb.hpp"
#include "kernel/contact/tangential/mindlin.hpp"
#include "kernel/contact/tangential/mindlin_deresiewicz.hpp"

namespace demcal::contact {

template <class... Models>
struct ModelList {
  static constexpr int kSize = sizeof...(Models);
  template <int I>
  using At = std::tuple_element_t<I, std::tuple<Models...>>;
};

using NormalModels = ModelList<normal::Hertz, normal::LinearSpringDashpot, normal::HystereticLinearSpring>;
using TangentialModels = ModelList<tangential::Mindlin, tangential::LinearSpringCoulomb,
                                   tangential::MindlinDeresiewicz, tangential::Coulomb>;
using AdhesionModels =
    ModelList<adhesion::None, adhesion::Constant, adhesion::LinearCohesion, adhesion::Jkr, adhesion::Bonded,
             adhesion::Capillary>;
using RollingModels = ModelList<rolling::None, rolling::ConstantTorque, rolling::Epsd>;

template <Slot S>
using ModelsOf = std::conditional_t<
    S == Slot::Normal, NormalModels,
    std::conditional_t<S == Slot::Tangential, TangentialModels,
                       std::conditional_t<S == Slot::Adhesion, AdhesionModels, RollingModels>>>;

namespace detail {
template <class M, class... Ms>
constexpr int index_in(ModelList<Ms...>) {
  int k = 0, found = -1;
  ((std::is_same_v<M, Ms> ? (found = k, ++k) : ++k), ...);
  return found;
}
template <class F, class... Ms>
auto visit(ModelList<Ms...>, int index, F&& f) {
  using Result = decltype(f.template operator()<typename ModelList<Ms...>::template At<0>>());
  Result out{};
  int k = 0;
  ((k++ == index ? void(out = f.template operator()<Ms>()) : void()), ...);
  return out;
}
template <class F, class... Ms>
void for_each(ModelList<Ms...>, F&& f) {
  (f.template operator()<Ms>(), ...);
}
}  // namespace detail

// The choice of model M in its slot.
template <class M>
constexpr SlotChoice<M::kSlot> choice_of() {
  constexpr int index = detail::index_in<M>(ModelsOf<M::kSlot>{});
  static_assert(index >= 0, "the model is not in its slot's list (models.hpp)");
  return {index};
}

// Whether `c` uses model M in M's slot.
template <class M>
constexpr bool uses(const ModelChoice& c) {
  return c.get<M::kSlot>() == choice_of<M>();
}

template <class Normal = NormalModels::At<0>, class Tangential = TangentialModels::At<0>,
          class Adhesion = AdhesionModels::At<0>, class Rolling = RollingModels::At<0>>
constexpr ModelChoice combination() {
  return {choice_of<Normal>(), choice_of<Tangential>(), choice_of<Adhesion>(), choice_of<Rolling>()};
}

// A combination's number, normal fastest, then tangential, adhesion, rolling: which compiled-loop
// shard holds it (force_engine_shard.hpp), at compile time and at run time alike.
constexpr int combination_number(const ModelChoice& m) {
  return m.normal.index +
         NormalModels::kSize *
             (m.tangential.index + TangentialModels::kSize * (m.adhesion.index + AdhesionModels::kSize * m.rolling.index));
}

// Calls f.template operator()<M>() for the model M that `c` chooses in its slot; returns its result
// (which must be default-constructible).
template <Slot S, class F>
auto visit_model(SlotChoice<S> c, F&& f) {
  return detail::visit(ModelsOf<S>{}, c.index, std::forward<F>(f));
}

// Calls f.template operator()<M>() for every model M of slot S, in list order.
template <Slot S, class F>
void for_each_model(F&& f) {
  detail::for_each(ModelsOf<S>{}, std::forward<F>(f));
}

// The combination rule at compile time (registry.cpp gives the reasons at run time): models that need
// the Hertz contact radius or spring pair only with a Hertzian normal model.
template <class N, class T, class A, class R>
constexpr bool valid_combination() {
  return N::kHertzian || !(T::kNeedsHertz || A::kNeedsHertz || R::kNeedsHertz);
}

}  // namespace demcal::contact
