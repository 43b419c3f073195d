#pragma once
// Parallel bonds (seed 000 eq. 14-18; EDEM's Hertz-Mindlin with bonding; Potyondy & Cundall 2004).
// At the formation time `bond_time` every listed pair closer than `bond_gap` (surface gap, m) is bonded
// by a cylinder of radius R_B = `bond_radius_ratio` x the smaller radius, A = pi R_B^2, J = pi R_B^4 / 2.
// While a bond is intact it replaces the contact law (seed 000: "the force ... is set to 0 and
// calculated using the following formulas"), incrementally:
//   dF_n = -v_n S_n A dt      (eq. 14; F_n > 0 compresses)     dF_t = -v_t S_t A dt      (eq. 15)
//   dM_n = -w_n S_t J dt      (eq. 16, twist)                  dM_t = -w_t S_n J/2 dt    (bending)
// Seed 000 prints eq. 17 with S_t; we use S_n, with which a bonded chain has the bending stiffness
// E I = S_n (J/2) x (segment length) of Euler-Bernoulli beam theory (Potyondy & Cundall's form).
// It breaks when (eq. 18) the tensile stress -F_n/A + |M_t| R_B / (J/2) exceeds `bond_normal_strength`
// or the shear stress |F_t|/A + |M_n| R_B / J exceeds `bond_shear_strength`; a broken bond never
// re-forms and the pair interacts through the contact law again. S_n, S_t in N/m^3.
// 2D (plane-strain discs of unit thickness, seed 002): the bond is a beam of rectangular section
// 2 R_B x 1 m, so A = 2 R_B [m^2 per m], I = (2 R_B)^3 / 12 [m^4 per m] takes the place of J/2, bending
// is in-plane only (omega along z, the normal in x-y) and there is no twist: dM_n = 0, and the stresses
// are -F_n/A + |M_t| R_B / I and |F_t|/A. A chain of bonds with S_n = E / (segment length) and 2 R_B = t
// then has both the axial stiffness E t and the bending stiffness E t^3 / 12 of a wall of thickness t.
// A pair whose `bond_radius_ratio` is 0 never bonds (and takes the contact law only).
// History (10 doubles): formed, broken, F_n, F_t (3), M_n, M_t (3).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/contact/sub_model.hpp"

namespace demcal::contact {
namespace param {
inline constexpr ModelParameter bond_normal_stiffness{"bond_normal_stiffness", "N/m^3", 1e10, "", positive(), "S_n"};
inline constexpr ModelParameter bond_shear_stiffness{"bond_shear_stiffness", "N/m^3", 1e10, "", positive(), "S_t"};
inline constexpr ModelParameter bond_normal_strength{"bond_normal_strength", "Pa", 1e5, "", positive(),
                                                "tensile strength sigma_max"};
inline constexpr ModelParameter bond_shear_strength{"bond_shear_strength", "Pa", 1e5, "", positive(),
                                               "shear strength tau_max"};
inline constexpr ModelParameter bond_radius_ratio{
    "bond_radius_ratio", "-", 1.0, "", at_least_zero(),
    "bond radius R_B / smaller particle radius (2D: half-width); 0: this pair never bonds"};
inline constexpr ModelParameter bond_gap{"bond_gap", "m", 0.0, "", at_least_zero(), "largest surface gap bonded at formation"};
inline constexpr ModelParameter bond_time{"bond_time", "s", 0.0, "", at_least_zero(), "when bonds form"};
}  // namespace param

namespace adhesion {

struct Bonded : SubModel<Slot::Adhesion> {
  static constexpr std::string_view kName = "bonded";
  static constexpr std::string_view kSummary =
      "parallel bonds (seed 000 eq. 14-18): formed at bond_time between pairs within bond_gap, incremental "
      "normal/shear force and twist/bending torque, broken by tensile or shear stress; replaces the contact law "
      "while intact. 2D discs: a unit-thickness beam section, A = 2 R_B, I = (2 R_B)^3 / 12, in-plane bending, "
      "no twist";
  static constexpr std::array kParameters{&param::bond_normal_stiffness, &param::bond_shear_stiffness,
                                          &param::bond_normal_strength,  &param::bond_shear_strength,
                                          &param::bond_radius_ratio,     &param::bond_gap,
                                          &param::bond_time};
  static constexpr int kHistory = 10;
  static constexpr bool kActive = false;            // no extra normal force on unbonded contacts
  static constexpr bool kActsBeyondContact = true;  // a bond holds across a gap
  static constexpr bool kBond = true;
  // Bond or contact law, formation, breakage: branches with much work on each side (ContactLoop).
  static constexpr bool kVectorLaw = false;
  struct Params {
    double normal_stiffness;  // S_n [N/m^3]
    double shear_stiffness;   // S_t [N/m^3]
    double normal_strength;   // sigma_max [Pa]
    double shear_strength;    // tau_max [Pa]
    double radius_ratio;      // R_B / min(r_i, r_j) [-]
    double gap;               // largest surface gap bonded at formation [m]
    double time;              // formation time [s]
    bool plane;               // 2D: rectangular unit-thickness section, in-plane bending, no twist
  };
  static Params resolve(const PairProperties& p) {
    const Interaction& i = p.interaction;
    return {i[param::bond_normal_stiffness], i[param::bond_shear_stiffness], i[param::bond_normal_strength],
            i[param::bond_shear_strength],   i[param::bond_radius_ratio],    i[param::bond_gap],
            i[param::bond_time],             p.dimension == 2};
  }
  // A bond adds a spring S A; its rotational mode (shear spring on a lever r against I = 0.4 m r^2 per
  // sphere) is sqrt(5/2) faster than the translational one of the pair, so dt_c = sqrt(m_min / (5 S A)),
  // S = max(S_n, S_t). 2D discs (I = m r^2 / 2, A = 2 R_B per unit thickness): the same mode has
  // omega^2 = 4 S A / m, dt_c = sqrt(m_min / (4 S A)). Walls and pairs that never bond add nothing.
  static StepLimit critical_step(const StepPair& p) {
    if (p.wall || !p.interaction) return {};
    const Interaction& in = *p.interaction;
    if (in[param::bond_radius_ratio] <= 0.0) return {};
    const bool discs = p.dimension == 2;
    const double r_b = in[param::bond_radius_ratio] * std::min(p.r_max_a, p.r_max_b);
    const double area = discs ? 2.0 * r_b : std::numbers::pi * r_b * r_b;
    const double k = std::max(in[param::bond_normal_stiffness], in[param::bond_shear_stiffness]) * area;
    return {std::sqrt(std::min(p.m_min_a, p.m_min_b) / ((discs ? 4.0 : 5.0) * k)), "bond_spring"};
  }
  static bool can_bond(const Params& p) { return p.radius_ratio > 0.0; }
  // Pairs stay listed up to this separation. An intact bond's stretch from its formation gap is at most
  // sigma_max / S_n (pure tension; bending only adds tensile stress), so twice that is a safe reach and
  // keeps the neighbour lists short when bonds are stiff; 2 r_eff caps it for soft, strong bonds.
  static double reach(const Params& p, double r_eff) {
    if (!can_bond(p)) return 0.0;
    return std::max(p.gap, std::min(2.0 * r_eff, p.gap + 2.0 * p.normal_strength / p.normal_stiffness));
  }
  // Bond section per pair: area A, bending second moment I, polar moment J (0 in 2D: no twist).
  struct Section {
    double r_b, area, bending, polar;
  };
  DEMCAL_FORCE_INLINE static Section section(const Params& p, double r_i, double r_j) {
    const double r_b = p.radius_ratio * std::min(r_i, r_j);
    if (p.plane) return {r_b, 2.0 * r_b, std::pow(2.0 * r_b, 3) / 12.0, 0.0};
    const double polar = 0.5 * std::numbers::pi * r_b * r_b * r_b * r_b;
    return {r_b, std::numbers::pi * r_b * r_b, 0.5 * polar, polar};
  }
  DEMCAL_FORCE_INLINE static AdhesionResult force(const Params&, const AdhesionInput& in, double*) {
    return {0.0, in.repulsive};
  }

  struct Outcome {
    PlainVec3 force, torque_i, torque_j;
    double normal_force;
    bool broke;
  };
  static bool formed(const double* h) { return h[0] != 0.0; }
  // Forms the bond if this step is the formation step and the pair is close enough.
  static void maybe_form(const Params& p, double* h, double time, double dt, double overlap) {
    if (h[0] != 0.0 || h[1] != 0.0 || !can_bond(p)) return;
    if (time >= p.time && time < p.time + dt && overlap >= -p.gap) {
      std::fill_n(h, kHistory, 0.0);
      h[0] = 1.0;
    }
  }
  DEMCAL_FORCE_INLINE static Outcome bond(const Params& p, double* h, const PlainVec3& n, double r_i, double r_j,
                                          double r_ci, double r_cj, const PlainVec3& v_rel, const PlainVec3& w_rel,
                                          double dt) {
    const Section sec = section(p, r_i, r_j);
    const double r_b = sec.r_b, area = sec.area, bending = sec.bending, polar = sec.polar;
    PlainVec3 f_t = PlainVec3::load(h + 3), m_t = PlainVec3::load(h + 7);
    double& f_n = h[2];
    double& m_n = h[6];
    rotate_onto_plane(f_t, n);
    rotate_onto_plane(m_t, n);
    const double v_n = v_rel.dot(n);
    const PlainVec3 v_t = v_rel - v_n * n;
    const double w_n = w_rel.dot(n);
    const PlainVec3 w_t = w_rel - w_n * n;
    f_n -= v_n * p.normal_stiffness * area * dt;
    f_t -= v_t * p.shear_stiffness * area * dt;
    m_n -= w_n * p.shear_stiffness * polar * dt;
    m_t -= w_t * p.normal_stiffness * bending * dt;
    const double tension = -f_n / area + m_t.norm() * r_b / bending;
    const double shear = f_t.norm() / area + (p.plane ? 0.0 : std::abs(m_n) * r_b / polar);
    if (tension > p.normal_strength || shear > p.shear_strength) {
      h[0] = 0.0;
      h[1] = 1.0;  // broken for good
      return {PlainVec3::Zero(), PlainVec3::Zero(), PlainVec3::Zero(), 0.0, true};
    }
    f_t.store(h + 3);
    m_t.store(h + 7);
    const PlainVec3 twist_bend = m_n * n + m_t;
    return {f_n * n + f_t, -r_ci * n.cross(f_t) + twist_bend, -r_cj * n.cross(f_t) - twist_bend, f_n, false};
  }
};

}  // namespace adhesion
}  // namespace demcal::contact
