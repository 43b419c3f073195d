#pragma once
// Which sub-model fills each slot of a contact model. The per-contact loop is compiled once per valid
// combination (see force_engine.hpp); this is the run-time choice that selects the compiled loop.
#include <string>

namespace demcal::contact {

enum class NormalKind { Hertz, LinearSpringDashpot, HystereticLinearSpring };
enum class TangentialKind { Mindlin, LinearSpringCoulomb, Coulomb, MindlinDeresiewicz };
enum class AdhesionKind { None, Constant, LinearCohesion, Jkr, Bonded };
enum class RollingKind { None, ConstantTorque, Epsd };

struct ModelChoice {
  NormalKind normal = NormalKind::Hertz;
  TangentialKind tangential = TangentialKind::Mindlin;
  AdhesionKind adhesion = AdhesionKind::None;
  RollingKind rolling = RollingKind::None;
};

// Why a combination is not meaningful, or "" when it is. The rule lives here, once, and both the
// scene readers and the compiled-loop table (force_engine_dispatch.hpp) follow it.
std::string invalid_combination_reason(const ModelChoice& m);

}  // namespace demcal::contact
