#pragma once
// The passive earth pressure on a wide, flat tillage blade (plane flow), in the form of McKyes (1985),
// "Soil Cutting and Tillage", after Reece (1965): a rigid soil wedge in front of the blade fails along
// a plane at the rupture angle beta to the horizontal, and the force on the blade is
//   P = w (gamma d^2 N_gamma + c d N_c + q d N_q + c_a d N_ca),
// with w the blade width, d its working depth, gamma the soil's unit weight, c its cohesion, q a
// surcharge on the surface, c_a the soil-tool adhesion, and with
//   den     = cos(alpha + delta) + sin(alpha + delta) cot(beta + phi)
//   N_gamma = (cot alpha + cot beta) / (2 den)
//   N_c     = (1 + cot beta cot(beta + phi)) / den
//   N_q     = (cot alpha + cot beta) / den
//   N_ca    = (1 - cot alpha cot(beta + phi)) / den,
// alpha the rake angle (blade to the horizontal, 90 degrees for a vertical blade), phi the internal
// friction angle, delta the soil-tool friction angle. P acts at delta to the blade's normal, so the
// horizontal draft is H = P sin(alpha + delta) and the vertical force V = P cos(alpha + delta)
// (positive down on the blade, the blade being drawn into the soil for alpha + delta < 90 degrees).
// beta is the angle that minimises N_gamma (the wedge the soil actually forms offers the least
// resistance; McKyes takes each factor at that one beta), found by golden-section search where den > 0
// and beta <= 90 degrees. SI units throughout.
namespace demcal {

struct WideBladeInput {
  double rake_deg = 90.0;       // alpha [degrees]
  double phi_deg = 30.0;        // soil internal friction angle [degrees]
  double delta_deg = 20.0;      // soil-tool friction angle [degrees]
  double depth = 0.1;           // d [m]
  double width = 1.0;           // w [m]
  double unit_weight = 16e3;    // gamma = rho g [N/m^3]
  double cohesion = 0.0;        // c [Pa]
  double surcharge = 0.0;       // q [Pa]
  double adhesion = 0.0;        // c_a [Pa]
};

struct WideBladeForce {
  double beta_deg = 0.0;  // rupture angle [degrees]
  double N_gamma = 0.0, N_c = 0.0, N_q = 0.0, N_ca = 0.0;
  double P = 0.0;  // total soil force on the blade [N]
  double H = 0.0;  // horizontal draft [N]
  double V = 0.0;  // vertical component [N], positive down
};

// The factors at a given rupture angle beta [degrees].
WideBladeForce wide_blade_at(const WideBladeInput& in, double beta_deg);
// At the beta that minimises N_gamma.
WideBladeForce wide_blade_force(const WideBladeInput& in);

}  // namespace demcal
