#pragma once

#include "doe/design.hpp"

namespace demcal::doe {

// Number of runs of the Plackett-Burman design for d factors: the smallest
// multiple of 4 strictly greater than d, so that d main effects plus the mean
// can be estimated.
int plackett_burman_runs(int d);

// Two-level screening design of Plackett & Burman (1946) for d factors in
// coded levels -1/+1: the first d non-constant columns of the normalised
// Hadamard matrix of order plackett_burman_runs(d) (see hadamard.hpp, which
// gives the published cyclic designs for N = 4, 8, 12, 20, 24 and Sylvester
// doubling for N = 16).  Every column is balanced and every pair of columns
// orthogonal.  Throws std::invalid_argument for d < 1 or when no Hadamard
// matrix of that order is constructed (N = 52, 92, 100, ...).
Eigen::MatrixXd plackett_burman_coded(int d);

// The coded design in unit space: -1 -> 0, +1 -> 1.
Design plackett_burman(int d);

}  // namespace demcal::doe
