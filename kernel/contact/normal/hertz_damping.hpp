#pragma once
// Restitution <-> damping coefficient of the Hertz spring-dashpot.
// In units where the impact speed, m* and 4/3 E* sqrt(R*) are 1 the contact obeys
//   s'' = -max(s^{3/2} + c sqrt(3/2) s^{1/4} s', 0),  s(0) = 0, s'(0) = 1,
// whatever the impact speed, so e = -s'(end of contact) is a function of c alone. We integrate it
// (RK4, fine step) and invert by bisection. Pure functions; results are memoised per e.
// The max(.., 0) is the contact's: the dashpot cannot pull the surfaces together (hertz.hpp). Without
// it the oscillator's restitution is the linear-oscillator formula's (tsuji_damping_coefficient) to the
// integration's accuracy (1e-6); with it, the formula's c gives too high a restitution (0.55 for 0.5),
// so the coefficient has to be solved.
namespace demcal::contact::normal {

// Restitution produced by damping coefficient c >= 0; `force_may_pull`: integrate without the max(.., 0).
double hertz_restitution(double c, bool force_may_pull = false);
// Damping coefficient giving restitution e in (0, 1] with the contact's max(.., 0); 0 for e = 1.
double hertz_damping_coefficient(double e);
// 2 sqrt(5/6) (-ln e) / sqrt(ln^2 e + pi^2) (Tsuji et al. 1992): the coefficient that gives e when the
// damped force may pull; the tangential dashpot of `mindlin` uses it (its spring never goes tensile).
double tsuji_damping_coefficient(double e);

}  // namespace demcal::contact::normal
