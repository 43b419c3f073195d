#pragma once
// Measured marker displacements (seed 002: 12 markers on the lining, 24 components) read from a CSV
// file and turned into value targets.
//
// Format: a header line `marker,dx_m,dy_m` (or `marker,dx,dy`), then one line per marker: a positive
// integer and two finite numbers [m]. Blank lines and lines starting with '#' are skipped (say there
// where the numbers come from). Each marker may appear once. Errors name the file and the line:
//   "targets.csv:4: expected marker,dx,dy with a positive integer marker and two numbers, got '3,0.1'".
#include <optional>
#include <string>
#include <vector>

#include "calibration/study/study.hpp"

namespace demcal::calibration {

struct MarkerDisplacement {
  int marker = 0;
  double dx = 0.0, dy = 0.0;  // [m]
};

// Throws InputError (file and line) for an unreadable or malformed file.
std::vector<MarkerDisplacement> read_marker_csv(const std::string& path);

// Two value targets per marker, named and measured as "<prefix>.<marker>.dx" and ".dy" (the lining
// scene's measurement names with prefix "markers"), each with `tolerance` [m].
std::vector<Target> marker_targets(const std::vector<MarkerDisplacement>& rows, const std::string& prefix,
                                   double tolerance);

}  // namespace demcal::calibration
