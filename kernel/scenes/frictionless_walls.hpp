#pragma once
// A frictionless twin of a wall material, for walls that must hold the soil in without shearing it:
// the side walls of a plane-flow soil bin (the wide blade of draft_force), whose friction would add
// a shear the plane problem does not have and carry part of the soil's weight (silo effect).
#include "kernel/materials/material.hpp"

namespace demcal {

// Adds a copy of material `wall` (named "<wall>_frictionless") whose interaction with `soil` is the
// soil-wall interaction with its sliding and rolling friction set to zero; returns its index.
int add_frictionless_twin(MaterialTable& table, int soil, int wall);

}  // namespace demcal
