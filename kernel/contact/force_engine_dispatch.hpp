#pragma once
// Picks the compiled ContactLoop for a run-time ModelChoice. Each normal model's instantiations live in
// their own .cpp (force_engine_<normal>.cpp) so the build can compile them in parallel.
#include <memory>
#include <type_traits>

#include "kernel/contact/adhesion/bonded.hpp"
#include "kernel/contact/adhesion/constant.hpp"
#include "kernel/contact/adhesion/jkr.hpp"
#include "kernel/contact/adhesion/linear_cohesion.hpp"
#include "kernel/contact/adhesion/none.hpp"
#include "kernel/contact/contact_loop.hpp"
#include "kernel/contact/normal/hertz.hpp"
#include "kernel/contact/rolling/constant_torque.hpp"
#include "kernel/contact/rolling/epsd.hpp"
#include "kernel/contact/rolling/none.hpp"
#include "kernel/contact/tangential/coulomb.hpp"
#include "kernel/contact/tangential/linear_spring_coulomb.hpp"
#include "kernel/contact/tangential/mindlin.hpp"
#include "kernel/contact/tangential/mindlin_deresiewicz.hpp"

namespace demcal::contact {

// Compile-time mirror of invalid_combination_reason(): the Mindlin stiffnesses and JKR's contact radius
// are Hertzian, so they pair only with the hertz normal model.
template <class N, class T, class A>
constexpr bool compiled_combination() {
  constexpr bool hertz = std::is_same_v<N, normal::Hertz>;
  constexpr bool mindlin = std::is_same_v<T, tangential::Mindlin> || std::is_same_v<T, tangential::MindlinDeresiewicz>;
  return (hertz || !mindlin) && (hertz || !std::is_same_v<A, adhesion::Jkr>);
}

template <class N, class T, class A>
std::unique_ptr<ForceEngine> with_rolling(const System& s) {
  if constexpr (!compiled_combination<N, T, A>()) {
    return nullptr;
  } else {
    switch (s.model.rolling) {
      case RollingKind::None: return std::make_unique<ContactLoop<N, T, A, rolling::None>>(s);
      case RollingKind::ConstantTorque: return std::make_unique<ContactLoop<N, T, A, rolling::ConstantTorque>>(s);
      case RollingKind::Epsd: return std::make_unique<ContactLoop<N, T, A, rolling::Epsd>>(s);
    }
    return nullptr;
  }
}

template <class N, class T>
std::unique_ptr<ForceEngine> with_adhesion(const System& s) {
  switch (s.model.adhesion) {
    case AdhesionKind::None: return with_rolling<N, T, adhesion::None>(s);
    case AdhesionKind::Constant: return with_rolling<N, T, adhesion::Constant>(s);
    case AdhesionKind::LinearCohesion: return with_rolling<N, T, adhesion::LinearCohesion>(s);
    case AdhesionKind::Jkr: return with_rolling<N, T, adhesion::Jkr>(s);
    case AdhesionKind::Bonded: return with_rolling<N, T, adhesion::Bonded>(s);
  }
  return nullptr;
}

template <class N>
std::unique_ptr<ForceEngine> with_tangential(const System& s) {
  switch (s.model.tangential) {
    case TangentialKind::Mindlin: return with_adhesion<N, tangential::Mindlin>(s);
    case TangentialKind::LinearSpringCoulomb: return with_adhesion<N, tangential::LinearSpringCoulomb>(s);
    case TangentialKind::Coulomb: return with_adhesion<N, tangential::Coulomb>(s);
    case TangentialKind::MindlinDeresiewicz: return with_adhesion<N, tangential::MindlinDeresiewicz>(s);
  }
  return nullptr;
}

std::unique_ptr<ForceEngine> make_hertz_engine(const System& s);
std::unique_ptr<ForceEngine> make_linear_spring_dashpot_engine(const System& s);
std::unique_ptr<ForceEngine> make_hysteretic_linear_spring_engine(const System& s);

}  // namespace demcal::contact
