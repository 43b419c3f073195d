#pragma once
// The angle of a heap from its free surface. Of the surface points given (a particle's centre plus its
// radius in z, or any sampled surface), those no other point stands above by more than half a bin width
// within half a bin width horizontally are the free surface (seen from above). Per azimuth sector, a straight line h(r) is
// fitted by least squares to those surface points themselves whose radius lies in a band of the heap
// radius (default 25 %-75 %), which leaves out the rounded apex and the toe where the heap runs out into
// single particles: a sector's line rests on every surface particle of its flank (about 30 on a heap of
// 1500 spheres), not on one highest point per radial bin. The angle of a sector is atan(-slope); the
// result is the mean and the spread of the sector angles. Pure function: no simulation state.
#include <vector>

#include "kernel/common/vec.hpp"

namespace demcal {

struct SurfaceFitOptions {
  Vec3 axis_point = Vec3::Zero();  // a point of the vertical heap axis [m] (its z is ignored)
  double base_z = 0.0;             // height of the surface the heap stands on [m]
  // Radial bin of the height profile that finds the heap radius, and twice the horizontal reach and the
  // height margin of "stands above" [m]: one particle diameter. > 0.
  double bin_width = 0.0;
  int sectors = 8;                 // azimuth sectors, each fitted separately
  double band_lo = 0.25, band_hi = 0.75;  // fitted radial band, as fractions of the heap radius
  // The heap radius is where the azimuth-mean height profile (the highest surface point per radial bin
  // and sector, empty bins as bare base) drops to base_z + toe_height (e.g. one particle diameter: a
  // lone particle on the base is not heap), interpolated between the bins either side.
  double toe_height = 0.0;  // [m]
  int min_points_per_sector = 3;  // sectors with fewer surface points in the band are skipped
};

struct SurfaceFit {
  bool ok = false;            // at least one sector could be fitted
  double angle_deg = 0.0;     // mean over the fitted sectors [deg]
  double angle_std_deg = 0.0; // sample standard deviation over sectors [deg]; 0 with one sector
  std::vector<double> sector_angles_deg;  // per fitted sector
  double heap_height = 0.0;   // highest surface point above base_z [m]
  double heap_radius = 0.0;   // [m], see SurfaceFitOptions::toe_height
  int surface_points = 0;     // points seen from above
  int sectors_fitted = 0;
};

SurfaceFit fit_heap_surface(const std::vector<Vec3>& surface_points, const SurfaceFitOptions& options);

}  // namespace demcal
