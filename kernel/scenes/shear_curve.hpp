#pragma once
// What a direct shear test reads off one shear stress-displacement curve: the peak, the residual
// (critical-state) strength and the dilation.
//   peak: the largest shear stress of the curve after a running mean over `smooth` samples (centred;
//     one sample's noise would otherwise set the peak), with the normal stress at that point;
//   residual: the means of shear and normal stress over the samples at displacements >= residual_from;
//   dilation: the lid's rise from the start of shearing [m], at the peak and at the end, and the
//     dilation angle at the peak, atan of the least-squares slope of lid height against displacement
//     over the samples within half a `slope_span` of the peak.
#include <vector>

namespace demcal {

struct ShearSample {
  double displacement = 0.0;  // of the upper half [m]
  double tau = 0.0;           // shear stress on the shear plane [Pa]
  double sigma = 0.0;         // normal stress on it [Pa]
  double lid_height = 0.0;    // [m]
};

struct ShearCurveResult {
  bool valid = false;           // a peak and at least one residual sample
  double tau_peak = 0.0, sigma_peak = 0.0, displacement_at_peak = 0.0;  // [Pa], [Pa], [m]
  double tau_residual = 0.0, sigma_residual = 0.0;                      // [Pa]
  int residual_samples = 0;
  double dilation_at_peak = 0.0, dilation_final = 0.0;  // [m], positive: the specimen grew taller
  double dilation_angle_at_peak_deg = 0.0;
};

ShearCurveResult analyse_shear_curve(const std::vector<ShearSample>& curve, int smooth, double residual_from,
                                     double slope_span);

}  // namespace demcal
