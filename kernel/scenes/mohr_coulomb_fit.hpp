#pragma once
// The Mohr-Coulomb failure line tau = c + sigma tan(phi) through (normal stress, shear stress) pairs,
// as a direct shear test reports them: ordinary least squares of tau on sigma over two or more normal
// stresses. With one pair the line is taken through the origin (c = 0, phi = atan(tau / sigma)): a
// single test cannot separate cohesion from friction, and a cohesionless soil is what one test most
// often characterises. A fit may give a slightly negative c for a cohesionless soil; it is reported as
// it is, since clipping it would bias phi.
#include <vector>

namespace demcal {

struct StressPoint {
  double sigma = 0.0;  // normal stress on the shear plane [Pa]
  double tau = 0.0;    // shear stress on it [Pa]
};

struct MohrCoulombLine {
  bool valid = false;        // at least one pair, and two distinct normal stresses when there are two or more
  double cohesion = 0.0;     // intercept c [Pa]
  double phi_deg = 0.0;      // internal friction angle [degrees], atan of the slope
  double r_squared = 0.0;    // coefficient of determination; 1 for one or two pairs (an exact line)
  int points = 0;
};

MohrCoulombLine fit_mohr_coulomb(const std::vector<StressPoint>& points);

}  // namespace demcal
