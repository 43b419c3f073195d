#include "kernel/scenes/frictionless_walls.hpp"

#include "kernel/contact/parameters.hpp"

namespace demcal {

int add_frictionless_twin(MaterialTable& table, int soil, int wall) {
  Material twin = table.material(wall);
  twin.name += "_frictionless";
  Interaction in = table.interaction(soil, wall);
  in.set(contact::param::friction, 0.0);
  in.set(contact::param::rolling_friction, 0.0);
  const int k = table.add_material(twin);
  table.set_interaction(soil, k, in);
  return k;
}

}  // namespace demcal
