#pragma once
// Which sub-model fills each slot of a contact model. The per-contact loop is compiled once per
// combination (see force_engine.hpp); this is the run-time choice that selects the compiled loop.
#include <string>

namespace demcal::contact {

enum class NormalKind { Hertz, LinearSpringDashpot };
enum class TangentialKind { Mindlin, LinearSpringCoulomb };
enum class AdhesionKind { None };
enum class RollingKind { None, ConstantTorque };

struct ModelChoice {
  NormalKind normal = NormalKind::Hertz;
  TangentialKind tangential = TangentialKind::Mindlin;
  AdhesionKind adhesion = AdhesionKind::None;
  RollingKind rolling = RollingKind::None;
};

}  // namespace demcal::contact
