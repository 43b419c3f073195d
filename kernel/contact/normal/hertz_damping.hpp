#pragma once
// Restitution <-> damping coefficient of the Hertz spring-dashpot.
// In units where the impact speed, m* and 4/3 E* sqrt(R*) are 1 the contact obeys
//   s'' = -s^{3/2} - c sqrt(3/2) s^{1/4} s',  s(0) = 0, s'(0) = 1,
// whatever the impact speed, so e = -s'(end of contact) is a function of c alone. We integrate it
// (RK4, fine step) and invert by bisection. Pure functions; results are memoised per e.
namespace demcal::contact::normal {

// Restitution produced by damping coefficient c >= 0.
double hertz_restitution(double c);
// Damping coefficient giving restitution e in (0, 1]; 0 for e = 1.
double hertz_damping_coefficient(double e);

}  // namespace demcal::contact::normal
