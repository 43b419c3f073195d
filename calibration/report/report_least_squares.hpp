#pragma once
// The report's table of the store's least-squares fits (Ceres optimizer runs): each fitted
// parameter with its three standard errors, from the targets' tolerances, scaled by the residuals'
// scatter, and what one packing alone moves it by (calibration/optimizers/optimizer.hpp,
// Uncertainty). Nothing is written for a store without such a fit.
#include <sstream>

#include "db/store.hpp"

namespace demcal::calibration {

void least_squares_section(std::ostringstream& o, const db::Store& store);

}  // namespace demcal::calibration
