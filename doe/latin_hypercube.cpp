#include "doe/latin_hypercube.hpp"

#include "doe/random.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace demcal::doe {
namespace {

// Squared distances are measured in stratum units on the integer stratum
// indices, so every distinct pair is at least sqrt(d) >= 1 apart and the
// phi_p terms d^-p stay in (0, 1].  The power is spelled out in basic IEEE
// operations rather than std::pow so that accept/reject decisions, and with
// them the design for a seed, do not depend on the math library.
double phi_term(std::int64_t squared_distance) {  // squared_distance^(-p/2), p = 50
  const double x = static_cast<double>(squared_distance);
  const double x2 = x * x;
  const double x4 = x2 * x2;
  const double x8 = x4 * x4;
  const double x16 = x8 * x8;
  return 1.0 / (x16 * x8 * x);
}

using Strata = Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic>;

std::int64_t squared_distance(const Strata& s, Eigen::Index a, Eigen::Index b) {
  return (s.row(a) - s.row(b)).squaredNorm();
}

// Change of phi_p^p when entries (a, k) and (b, k) are exchanged.  Only the
// pairs involving a or b change, and the distance between a and b does not.
double exchange_delta(const Strata& s, Eigen::Index a, Eigen::Index b,
                      Eigen::Index k) {
  double delta = 0.0;
  for (Eigen::Index l = 0; l < s.rows(); ++l) {
    if (l == a || l == b) continue;
    const std::int64_t da = s(a, k) - s(l, k);
    const std::int64_t db = s(b, k) - s(l, k);
    const std::int64_t old_a = squared_distance(s, a, l);
    const std::int64_t old_b = squared_distance(s, b, l);
    const std::int64_t new_a = old_a - da * da + db * db;
    const std::int64_t new_b = old_b - db * db + da * da;
    delta += phi_term(new_a) - phi_term(old_a) + phi_term(new_b) - phi_term(old_b);
  }
  return delta;
}

}  // namespace

Design latin_hypercube(int n, int d, std::uint64_t seed, int maximin_iterations) {
  if (n <= 0) {
    throw std::invalid_argument("latin_hypercube: expected n > 0, got " +
                                std::to_string(n));
  }
  if (d <= 0) {
    throw std::invalid_argument("latin_hypercube: expected d > 0, got " +
                                std::to_string(d));
  }
  if (maximin_iterations < 0) {
    throw std::invalid_argument(
        "latin_hypercube: expected maximin_iterations >= 0, got " +
        std::to_string(maximin_iterations));
  }

  detail::SplitMix64 rng(detail::mix64(seed ^ 0x4C48535F6D61786DULL));
  Strata strata(n, d);
  for (Eigen::Index k = 0; k < d; ++k) {
    for (Eigen::Index i = 0; i < n; ++i) strata(i, k) = i;
    for (Eigen::Index i = n - 1; i > 0; --i) {  // Fisher-Yates
      const auto j = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(i) + 1));
      std::swap(strata(i, k), strata(j, k));
    }
  }

  // With fewer than three points or one dimension every exchange leaves the
  // multiset of distances unchanged, so there is nothing to optimise.
  if (n >= 3 && d >= 2) {
    for (int it = 0; it < maximin_iterations; ++it) {
      const auto k = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(d)));
      const auto a = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(n)));
      auto b = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(n - 1)));
      if (b >= a) ++b;
      if (exchange_delta(strata, a, b, k) < 0.0) std::swap(strata(a, k), strata(b, k));
    }
  }

  return ((strata.cast<double>().array() + 0.5) / n).matrix();
}

double min_pairwise_distance(const Design& design) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < design.rows(); ++i) {
    for (Eigen::Index j = i + 1; j < design.rows(); ++j) {
      best = std::min(best, (design.row(i) - design.row(j)).squaredNorm());
    }
  }
  return std::sqrt(best);
}

}  // namespace demcal::doe
