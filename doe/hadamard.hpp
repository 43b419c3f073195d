#pragma once

#include <Eigen/Dense>

namespace demcal::doe {

// Normalised Hadamard matrix of order n (entries +-1, H^T H = n I, first
// column all +1), built from
//   Paley's first construction when n - 1 is a prime (n = 4, 8, 12, 20, 24,
//   32, 44, 48, ...), laid out as the cyclic Plackett-Burman design (Paley
//   1933, J. Math. Phys. 12; Plackett & Burman 1946, Biometrika 33): rows
//   0..n-2 are successive right shifts of the quadratic-residue generator,
//   whose first row for n = 12 is + + - + + + - - - + -, and the last row
//   is all -1 apart from the first column;
//   Sylvester doubling [[H, H], [H, -H]] when order n / 2 is available
//   (n = 2, 16, 40, 56, 64, ...; order 1 is [1]);
//   Paley's second construction when n / 2 - 1 is a prime congruent to 1
//   mod 4 (n = 28, 36, 76, ...).
// Throws std::invalid_argument for orders none of these reach (e.g. 52, 92,
// 100) and for n < 1.
Eigen::MatrixXd hadamard(int n);

// Whether hadamard(n) succeeds.
bool hadamard_supported(int n);

}  // namespace demcal::doe
