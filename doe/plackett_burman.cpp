#include "doe/plackett_burman.hpp"

#include "doe/hadamard.hpp"

#include <stdexcept>
#include <string>

namespace demcal::doe {

int plackett_burman_runs(int d) {
  if (d < 1) {
    throw std::invalid_argument("plackett_burman: expected d >= 1, got " +
                                std::to_string(d));
  }
  return (d / 4 + 1) * 4;
}

Eigen::MatrixXd plackett_burman_coded(int d) {
  const int runs = plackett_burman_runs(d);
  if (!hadamard_supported(runs)) {
    throw std::invalid_argument("plackett_burman: no " + std::to_string(runs) +
                                "-run design is constructed for d = " +
                                std::to_string(d) +
                                "; expected a run count N with N - 1 prime, "
                                "N / 2 - 1 a prime = 1 mod 4, or N / 2 supported");
  }
  // Column 0 of a normalised Hadamard matrix is the constant term.
  return hadamard(runs).middleCols(1, d);
}

Design plackett_burman(int d) { return coded_to_unit(plackett_burman_coded(d), 1.0); }

}  // namespace demcal::doe
