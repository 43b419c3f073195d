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

// A trend left in a window: the least-squares line through the batch means of samples[first..]. MSER
// finds where the start-up bias stops paying for itself, not that the signal has stopped rising: a
// force that keeps climbing slowly gives a window, a small standard error and a mean below the value
// it is heading for. `relative` is the change the line predicts over the window, over |mean|;
// `t` the slope over its standard error. Batch means of a force trace are correlated, so t overstates
// the evidence: read `relative` against the precision asked for, and t only as "clearly there".
struct WindowDrift {
  double relative = 0.0;
  double t = 0.0;  // 0 when fewer than three batches
};
WindowDrift window_drift(const std::vector<double>& samples, int first, int batch = 5);

}  // namespace demcal
