#pragma once
// Interaction parameters that several sub-models read. A parameter only one model reads is declared in
// that model's header. Names equal the JSON keys of an interaction block; SI units.
#include "kernel/materials/interaction.hpp"

namespace demcal::contact::param {

inline constexpr ModelParameter restitution{
    "restitution", "-", 0.5, "", {1e-4, 1.0, false, false, false},
    "normal coefficient of restitution e in [1e-4, 1]; sets the dashpot (the unloading stiffness of "
    "hysteretic_linear_spring). Below 1e-4 a contact is plastic in effect, the Hertz damping solve "
    "takes minutes to resolve it and hysteretic_linear_spring's unloading stiffness k1 / e^2 overflows the step"};
inline constexpr ModelParameter friction{"friction", "-", 0.5, "", at_least_zero(1e6),
                                    "sliding (static) friction coefficient mu; |F_t| <= mu F_n"};
inline constexpr ModelParameter normal_stiffness{
    "normal_stiffness", "N/m", std::nullopt, "derived", positive(),
    "k_n of the linear normal models (the loading stiffness k1 of hysteretic_linear_spring); when absent, "
    "E_i pi r_i / 2 and E_j pi r_j / 2 in series (seed 002: E A / d per body)"};
inline constexpr ModelParameter damping_ratio{
    "damping_ratio", "-", std::nullopt, "from restitution", at_least_zero(1.0),
    "linear normal dashpot as a fraction of critical, alpha_c (seed 002 eq. 4-5); overrides restitution"};
inline constexpr ModelParameter tangential_stiffness_ratio{
    "tangential_stiffness_ratio", "-", 2.0 / 7.0, "", positive(),
    "k_t / k_n (coulomb: used only by the epsd rolling model)"};
inline constexpr ModelParameter rolling_friction{
    "rolling_friction", "-", 0.0, "", at_least_zero(1e6),
    "rolling friction coefficient: mu_r of constant_torque, epsilon of epsd (the limit's lever arm over "
    "the mean radius)"};

}  // namespace demcal::contact::param
