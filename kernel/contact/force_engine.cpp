#include "kernel/contact/force_engine.hpp"

#include <stdexcept>

#include "kernel/contact/force_engine_dispatch.hpp"

namespace demcal::contact {

std::unique_ptr<ForceEngine> make_force_engine(const System& s) {
  const std::string why = invalid_combination_reason(s.model);
  if (!why.empty()) throw std::invalid_argument(why);
  std::unique_ptr<ForceEngine> engine;
  switch (s.model.normal) {
    case NormalKind::Hertz: engine = make_hertz_engine(s); break;
    case NormalKind::LinearSpringDashpot: engine = make_linear_spring_dashpot_engine(s); break;
    case NormalKind::HystereticLinearSpring: engine = make_hysteretic_linear_spring_engine(s); break;
  }
  if (!engine) throw std::logic_error("no compiled contact loop for a combination the registry accepts");
  return engine;
}

}  // namespace demcal::contact
