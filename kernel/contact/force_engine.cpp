#include "kernel/contact/force_engine.hpp"

#include "kernel/contact/contact_loop.hpp"
#include "kernel/contact/normal/hertz.hpp"
#include "kernel/contact/normal/linear_spring_dashpot.hpp"
#include "kernel/contact/rolling/constant_torque.hpp"
#include "kernel/contact/rolling/none.hpp"
#include "kernel/contact/tangential/linear_spring_coulomb.hpp"
#include "kernel/contact/tangential/mindlin.hpp"

namespace demcal::contact {

namespace {

template <class N, class T>
std::unique_ptr<ForceEngine> with_rolling(const System& s) {
  switch (s.model.rolling) {
    case RollingKind::None: return std::make_unique<ContactLoop<N, T, rolling::None>>(s);
    case RollingKind::ConstantTorque: return std::make_unique<ContactLoop<N, T, rolling::ConstantTorque>>(s);
  }
  return nullptr;
}

template <class N>
std::unique_ptr<ForceEngine> with_tangential(const System& s) {
  switch (s.model.tangential) {
    case TangentialKind::Mindlin: return with_rolling<N, tangential::Mindlin>(s);
    case TangentialKind::LinearSpringCoulomb: return with_rolling<N, tangential::LinearSpringCoulomb>(s);
  }
  return nullptr;
}

}  // namespace

std::unique_ptr<ForceEngine> make_force_engine(const System& s) {
  switch (s.model.normal) {
    case NormalKind::Hertz: return with_tangential<normal::Hertz>(s);
    case NormalKind::LinearSpringDashpot: return with_tangential<normal::LinearSpringDashpot>(s);
  }
  return nullptr;
}

}  // namespace demcal::contact
