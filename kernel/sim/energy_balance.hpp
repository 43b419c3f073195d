#pragma once
// The watchdog's energy balance: a test that the integration creates no energy.
//
// With H = kinetic + gravitational potential + elastic energy stored in the normal springs - work
// put in from outside (walls, fixed particles moving at a set velocity, a change of gravity), physics
// only ever lowers H: contact damping, friction and plastic loading remove energy, nothing else
// adds any. So H rising above its lowest value so far is energy the time integration made up (a step
// too long for the stiffest contact, a collision that starts between two steps and misses its
// energy: the elastic box at 0.4 x Rayleigh gains 1.7 times its energy over 5e6 steps, below
// any speed or overlap limit). The test:
//   created = H - min over the run of H  >  max_energy_gain x (largest kinetic + elastic energy seen)
// ends the run. Measured against the largest energy that was ever in motion or in the springs
// (gravitational energy has an arbitrary zero, so it cannot be the scale); the default, 10 %, sits
// between the elastic box's worst excursion at 0.2 x Rayleigh (H's random walk, +-3 % of that
// scale over 10^7 steps, see docs/validation.md) and the growth at 0.4 x.
//
// Sufficient, not exact: dissipation is not summed (that would need every dashpot's and slider's power
// in the contact loop), so energy created while more is dissipated goes unseen; what the test sees is
// a net gain, which no physical run can show. The elastic energy is 2/5 F delta per contact for the
// Hertz spring, 1/2 F delta for the linear ones, from the last recorded normal force, which includes
// the dashpot: while the force pushes, that error only lowers H (see energy_balance.cpp); at the end
// of a damped impact the recorded force turns tensile while the spring still holds a little energy,
// which then shows as a gain of at most 4 zeta^2 e^2 of the impact's kinetic energy (zeta the damping
// ratio: about 5 % at e = 0.3 to 0.5, 1 % at e = 0.1 or 0.8), below the tolerance. Tangential and rolling springs are left out (a fraction mu^2 of the normal
// springs' energy at most, released as the contacts unload). Adhesive and bonded combinations are not
// tested: the energy of adhesion (negative, released when surfaces snap together) and of the bonds'
// springs would need their own potentials, so for them only the speed and overlap limits watch.
//
// Cost: every step the walls' and moving fixed particles' power (a few dot products per wall, a pass
// over the particles only when some are fixed and moving); every `energy_check_every` steps one pass
// over the particles and the contacts, as cheap as a tenth of a step. `demcal bench` reports it.
#include <cstdint>
#include <string>
#include <vector>

#include "kernel/sim/system.hpp"

namespace demcal {

// Elastic energy stored in the normal springs of the touching pairs and wall contacts [J]: 2/5 F delta
// for the Hertz spring (the integral of F = k delta^{3/2}), 1/2 F delta for the linear ones, from the
// last recorded normal force (dashpot included: exact without damping, an estimate with it).
double normal_spring_energy(const System& s);

struct EnergyFigures {
  double kinetic = 0.0, potential = 0.0, elastic = 0.0;  // [J]
  double work_in = 0.0;   // put in from outside since the start [J]
  double balance = 0.0;   // H = kinetic + potential + elastic - work_in [J]
  double lowest = 0.0;    // lowest H so far [J]
  double scale = 0.0;     // largest kinetic + elastic so far [J]
  double created() const { return balance - lowest; }
};

class EnergyBalance {
 public:
  // Whether the combination and limits of `s` call for the test (see the header comment).
  static bool applies(const System& s);
  // Starts the balance on `s` after its first force evaluation; `kinetic` = Simulation::kinetic_energy().
  void start(const System& s, double kinetic);
  bool active() const { return active_; }
  // After each step's forces: the power of the walls and of the moving fixed particles, integrated
  // over the step by the trapezoid rule (wall work also goes to WallState::work).
  void account_step(System& s, double dt);
  // Whether this step is one on which check() is due.
  bool due(std::int64_t step) const { return active_ && step % every_ == 0; }
  // Evaluates the balance; returns "" or why the run must stop.
  std::string check(const System& s, double kinetic);
  const EnergyFigures& figures() const { return figures_; }

 private:
  double external_power(const System& s, std::vector<double>& wall_power) const;
  Vec3 mass_moment(const System& s) const;  // sum of m x over the mobile bodies [kg m]

  bool active_ = false;
  int every_ = 1;
  double tolerance_ = 0.0;
  bool fixed_movers_ = false;   // some fixed particle moves or spins
  std::vector<double> wall_power_, wall_power_before_;  // at this step and the one before [W]
  double fixed_power_ = 0.0;        // of the moving fixed particles at the last step [W]
  double work_in_ = 0.0;            // [J]
  Vec3 gravity_ = Vec3::Zero();     // at the last check [m/s^2]
  Vec3 moment_ = Vec3::Zero();      // sum m x at the last check [kg m]
  EnergyFigures figures_;
};

}  // namespace demcal
