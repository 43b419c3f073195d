#include "doe/full_factorial.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace demcal::doe {
namespace {

// A guard against accidental combinatorial explosion, not a hard limit of the
// construction: 2^27 points already exceed any simulation campaign.
constexpr std::int64_t kMaxPoints = std::int64_t{1} << 27;

}  // namespace

Design full_factorial(const std::vector<int>& levels) {
  if (levels.empty()) {
    throw std::invalid_argument("full_factorial: expected at least one dimension");
  }
  std::int64_t points = 1;
  for (std::size_t j = 0; j < levels.size(); ++j) {
    if (levels[j] < 1) {
      throw std::invalid_argument("full_factorial: expected levels >= 1, got " +
                                  std::to_string(levels[j]) + " for dimension " +
                                  std::to_string(j));
    }
    points *= levels[j];
    if (points > kMaxPoints) {
      throw std::invalid_argument("full_factorial: expected at most 2^27 points");
    }
  }

  const auto d = static_cast<Eigen::Index>(levels.size());
  Design design(points, d);
  std::vector<int> index(levels.size(), 0);
  for (std::int64_t row = 0; row < points; ++row) {
    for (Eigen::Index j = 0; j < d; ++j) {
      const int k = levels[static_cast<std::size_t>(j)];
      design(row, j) = k == 1 ? 0.5 : static_cast<double>(index[j]) / (k - 1);
    }
    for (Eigen::Index j = d - 1; j >= 0; --j) {
      if (++index[j] < levels[j]) break;
      index[j] = 0;
    }
  }
  return design;
}

}  // namespace demcal::doe
