#pragma once
// Which sub-model fills each slot of a contact model: its position in the slot's list
// (kernel/contact/models.hpp; the first of each list is the default). The per-contact loop is compiled
// once per valid combination (force_engine_shard.hpp); this is the run-time choice that selects it.
// Name a choice by its types: combination<normal::Hertz, tangential::Mindlin>() and
// uses<adhesion::Bonded>(choice) (models.hpp).
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact {

template <Slot S>
struct SlotChoice {
  static constexpr Slot kSlot = S;
  int index = 0;
  friend bool operator==(SlotChoice, SlotChoice) = default;
};

using NormalChoice = SlotChoice<Slot::Normal>;
using TangentialChoice = SlotChoice<Slot::Tangential>;
using AdhesionChoice = SlotChoice<Slot::Adhesion>;
using RollingChoice = SlotChoice<Slot::Rolling>;

struct ModelChoice {
  SlotChoice<Slot::Normal> normal = {};
  SlotChoice<Slot::Tangential> tangential = {};
  SlotChoice<Slot::Adhesion> adhesion = {};
  SlotChoice<Slot::Rolling> rolling = {};

  template <Slot S>
  constexpr const SlotChoice<S>& get() const {
    if constexpr (S == Slot::Normal) return normal;
    else if constexpr (S == Slot::Tangential) return tangential;
    else if constexpr (S == Slot::Adhesion) return adhesion;
    else return rolling;
  }
  template <Slot S>
  constexpr SlotChoice<S>& get() {
    return const_cast<SlotChoice<S>&>(static_cast<const ModelChoice&>(*this).get<S>());
  }
  friend bool operator==(const ModelChoice&, const ModelChoice&) = default;
};

}  // namespace demcal::contact
