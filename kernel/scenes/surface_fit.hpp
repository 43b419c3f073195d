#pragma once
// The angle of a heap from its free surface. Surface points (a particle's centre plus its radius in z,
// or any sampled surface) are binned by radius and azimuth about the heap axis; the highest point of each
// bin is the surface there. Per azimuth sector, a straight line h(r) is fitted by least squares to the
// bins whose radius lies in a band of the heap radius (default 25 %-75 %), which leaves out the rounded
// apex and the toe where the heap runs out into single particles. The angle of a sector is atan(-slope);
// the result is the mean and the spread of the sector angles. Pure function: no simulation state.
#include <vector>

#include "kernel/common/vec.hpp"

namespace demcal {

struct SurfaceFitOptions {
  Vec3 axis_point = Vec3::Zero();  // a point of the vertical heap axis [m] (its z is ignored)
  double base_z = 0.0;             // height of the surface the heap stands on [m]
  double bin_width = 0.0;          // radial bin width [m], e.g. one particle diameter; > 0
  int sectors = 8;                 // azimuth sectors, each fitted separately
  double band_lo = 0.25, band_hi = 0.75;  // fitted radial band, as fractions of the heap radius
  // The heap radius is the outermost radial bin whose azimuth-mean surface height is above
  // base_z + toe_height (e.g. one particle diameter: a lone particle on the base is not heap).
  double toe_height = 0.0;  // [m]
  int min_bins_per_sector = 3;  // sectors with fewer bins in the band are skipped
};

struct SurfaceFit {
  bool ok = false;            // at least one sector could be fitted
  double angle_deg = 0.0;     // mean over the fitted sectors [deg]
  double angle_std_deg = 0.0; // sample standard deviation over sectors [deg]; 0 with one sector
  std::vector<double> sector_angles_deg;  // per fitted sector
  double heap_height = 0.0;   // highest surface point above base_z [m]
  double heap_radius = 0.0;   // [m], see SurfaceFitOptions::toe_height
  int sectors_fitted = 0;
};

SurfaceFit fit_heap_surface(const std::vector<Vec3>& surface_points, const SurfaceFitOptions& options);

}  // namespace demcal
