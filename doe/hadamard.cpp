#include "doe/hadamard.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace demcal::doe {
namespace {

bool is_prime(int q) {
  if (q < 2) return false;
  for (int f = 2; f * f <= q; ++f) {
    if (q % f == 0) return false;
  }
  return true;
}

// Quadratic character modulo the prime q: +1 on non-zero squares, -1 on
// non-squares, 0 at 0.
std::vector<int> quadratic_character(int q) {
  std::vector<int> chi(static_cast<std::size_t>(q), -1);
  chi[0] = 0;
  for (long long x = 1; x < q; ++x) chi[static_cast<std::size_t>(x * x % q)] = 1;
  return chi;
}

bool paley_one(int n) { return n >= 4 && n % 4 == 0 && is_prime(n - 1); }
bool doubling(int n) { return n % 2 == 0 && hadamard_supported(n / 2); }
bool paley_two(int n) {
  return n % 4 == 0 && is_prime(n / 2 - 1) && (n / 2 - 1) % 4 == 1;
}

// Rows r = 0..q-1 carry g[(j - r) mod q] in column j + 1, with g[0] = +1 and
// g[i] = chi(i); the periodic autocorrelation of g is -1 at every non-zero
// lag, which the final row of -1 cancels.
Eigen::MatrixXd paley_one_matrix(int n) {
  const int q = n - 1;
  const std::vector<int> chi = quadratic_character(q);
  Eigen::MatrixXd h = Eigen::MatrixXd::Ones(n, n);
  for (int r = 0; r < q; ++r) {
    for (int j = 0; j < q; ++j) {
      const int lag = ((j - r) % q + q) % q;
      h(r, j + 1) = lag == 0 ? 1.0 : chi[static_cast<std::size_t>(lag)];
    }
  }
  for (int j = 1; j < n; ++j) h(q, j) = -1.0;
  return h;
}

// H = C (x) [[1, 1], [1, -1]] + I (x) [[1, -1], [-1, -1]] with C the
// symmetric conference matrix bordering the Jacobsthal matrix of q.
Eigen::MatrixXd paley_two_matrix(int n) {
  const int q = n / 2 - 1;
  const std::vector<int> chi = quadratic_character(q);
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(q + 1, q + 1);
  for (int i = 1; i <= q; ++i) {
    c(0, i) = 1.0;
    c(i, 0) = 1.0;
    for (int j = 1; j <= q; ++j) {
      c(i, j) = chi[static_cast<std::size_t>(((j - i) % q + q) % q)];
    }
  }
  Eigen::MatrixXd h(n, n);
  for (int i = 0; i <= q; ++i) {
    for (int j = 0; j <= q; ++j) {
      if (i == j) {
        h.block<2, 2>(2 * i, 2 * j) << 1.0, -1.0, -1.0, -1.0;
      } else {
        h.block<2, 2>(2 * i, 2 * j) << c(i, j), c(i, j), c(i, j), -c(i, j);
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    if (h(i, 0) < 0.0) h.row(i) *= -1.0;
  }
  return h;
}

}  // namespace

bool hadamard_supported(int n) {
  if (n == 1 || n == 2) return true;
  if (n < 1) return false;
  return paley_one(n) || doubling(n) || paley_two(n);
}

Eigen::MatrixXd hadamard(int n) {
  if (n == 1) return Eigen::MatrixXd::Ones(1, 1);
  if (paley_one(n)) return paley_one_matrix(n);
  if (doubling(n)) {
    const Eigen::MatrixXd half = hadamard(n / 2);
    const int m = n / 2;
    Eigen::MatrixXd h(n, n);
    h.topLeftCorner(m, m) = half;
    h.topRightCorner(m, m) = half;
    h.bottomLeftCorner(m, m) = half;
    h.bottomRightCorner(m, m) = -half;
    return h;
  }
  if (paley_two(n)) return paley_two_matrix(n);
  throw std::invalid_argument(
      "hadamard: expected an order reachable by Paley or Sylvester "
      "constructions (1, 2, 4, 8, 12, ..., not e.g. 52 or 92), got " +
      std::to_string(n));
}

}  // namespace demcal::doe
