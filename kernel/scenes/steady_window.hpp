#pragma once
// Where a force signal becomes steady: MSER-5 truncation (White 1997). The series is grouped in batches
// of 5; the start of the steady window is the batch boundary d that minimises the squared standard error
// of the remaining batch means, sum((b_i - mean)^2) / (n - d)^2, searched over the first half of the
// batches (a minimum in the second half means the series never settled). The statistics are over the
// raw samples from that point on; the standard error of the mean comes from the batch means.
#include <vector>

namespace demcal {

struct SteadyWindow {
  bool found = false;      // false: fewer than 4 batches, or the minimum lies in the second half
  int first = 0;           // first sample of the window
  double mean = 0.0, std = 0.0, cv = 0.0;  // cv = std / |mean|
  double standard_error = 0.0;             // of the mean, from batch means
};

SteadyWindow steady_window(const std::vector<double>& samples, int batch = 5);

}  // namespace demcal
