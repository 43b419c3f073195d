#pragma once
// `demcal report DB --html FILE`: one self-contained HTML page (inline CSS and SVG, no scripts, no
// network) of a campaign's store: the counts, the ranking, a pass/fail matrix of the model
// combinations (each at its best point) against every criterion, the calibrated parameters of the
// ranked points with their uncertainty (report_parameters.hpp), cost against objective, with
// several fidelity levels the speed against error of each level (calibration/report/report_speed_error.hpp),
// the response of each measurement to each varied parameter (each fidelity level apart), the failed
// and unstable trials with their reasons, and the stored force traces of the best points.
#include <cstdint>
#include <string>
#include <vector>

#include "db/store.hpp"

namespace demcal::calibration {

struct ReportOptions {
  int top = 30;               // ranking rows shown
  int max_measurements = 12;  // response plots: at most this many measurements (criteria first)
  int traced_points = 3;      // best points whose stored series are drawn
  int max_speed_error_plots = 8;  // speed-against-error plots (criteria first; the table has all)
  double max_error = 0.05;        // speed against error: the error a cheaper level may have
  // Only the points of these studies (a stage's, `--stage NAME`), ranked among themselves; empty:
  // every point of the store. The counts and the failures stay the whole store's.
  std::vector<std::int64_t> studies;
  std::string stage;  // its name, for the title
};

std::string report_html(const db::Store& store, const ReportOptions& options = {});

}  // namespace demcal::calibration
