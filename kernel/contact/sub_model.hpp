#pragma once
// What a contact sub-model header declares. A sub-model is one struct in one header
// (kernel/contact/<slot>/<name>.hpp) that derives from SubModel<its slot> and states:
//   kName, kSummary     its JSON name and a one-line description (`demcal models`)
//   kParameters         the interaction parameters it reads (kernel/materials/interaction.hpp)
//   kHistory            doubles of per-contact history it keeps
//   traits              below; the base gives the common value, a header restates only what differs
//   Params, resolve()   its constants for one pair of materials, from PairProperties
//   its law            force() (normal, tangential, adhesion) or torque() (rolling)
//   critical_step()     normal models: the stiffest contact's step limit for a pair of materials;
//                       any other model with a spring of its own (a bond) may add one
//   tangential_damping() normal models: the coefficient c of the dashpot -c sqrt(m* k_t) v_t that a
//                       tangential spring whose stiffness follows the normal one (linear_spring_coulomb)
//                       takes, so that its damping is the normal dashpot's
//   reach()             models acting beyond contact: how far past contact a touching pair still
//                       interacts, reach(params, R*) or, where it depends on each radius, reach(params, r_i, r_j)
//   out_of_range()      optional: why a material's interaction with itself lies outside the law's range
//                       of validity ("" when inside); the scene is then refused (scene_common.cpp)
// and is listed once in its slot's list in kernel/contact/models.hpp. The registry, the parsing of
// interaction blocks, the combination and 2D rules, the compiled loops, the critical step and
// `demcal models` all follow from those declarations.
#include <array>
#include <limits>
#include <string>
#include <string_view>

#include "kernel/materials/material.hpp"

namespace demcal::contact {

enum class Slot { Normal, Tangential, Adhesion, Rolling };

// One pair of materials that can meet, as a critical-step rule sees it (kernel/sim/time_step.cpp).
// For a wall, b is the wall's material and the b extremes repeat a's (the wall acts as a body of the
// particle's size).
struct StepPair {
  const Material& a;
  const Material& b;
  const Interaction* interaction;  // nullptr when the two have none
  bool wall;
  int dimension;
  double m_min_a, m_min_b;  // smallest particle masses [kg]
  double r_min_a, r_min_b;  // smallest radii [m]
  double r_max_a, r_max_b;  // largest radii [m]
  // Reduced mass of the lightest pair (a wall: the lightest particle's mass) [kg].
  double m_eff() const { return wall ? m_min_a : m_min_a * m_min_b / (m_min_a + m_min_b); }
};

// A step limit and the rule that set it ("rayleigh", "linear_spring", ...); infinite when none applies.
struct StepLimit {
  double seconds = std::numeric_limits<double>::infinity();
  std::string_view rule;
};

template <Slot S>
struct SubModel {
  static constexpr Slot kSlot = S;
  static constexpr int kHistory = 0;
  static constexpr std::array<const ModelParameter*, 0> kParameters{};
  // The law runs vectorised over a batch of contacts. False for laws whose branches carry much work
  // (a vector loop would run both sides for every contact).
  static constexpr bool kVectorLaw = true;
  // Needs the Hertz normal model (its contact radius or its spring), and why, for the error message.
  static constexpr bool kNeedsHertz = false;
  static constexpr std::string_view kNeedsHertzBecause = "";
  // Meaningful for 2D plane-strain discs of unit thickness; if not, why (for the error message).
  static constexpr bool kValidIn2d = true;
  static constexpr std::string_view kNot2dBecause = "Hertzian contact of spheres";
  // Acts on pairs whose surfaces are apart (the neighbour search must see them: interaction_reach()).
  static constexpr bool kActsBeyondContact = false;
  // Adds to the contact (false for the `none` models, so the loop skips them at compile time).
  static constexpr bool kActive = true;
  // Normal models: provides the Hertz contact radius and spring that kNeedsHertz models rely on.
  static constexpr bool kHertzian = false;
  // Adhesion models: a bond that replaces the contact law while intact (maybe_form, formed, bond).
  static constexpr bool kBond = false;
  // Rolling models: needs the tangential model's stiffness (Tangential::stiffness).
  static constexpr bool kNeedsTangentialStiffness = false;
  static std::string out_of_range(const PairProperties&) { return ""; }
};

}  // namespace demcal::contact
