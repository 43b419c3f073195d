#include "doe/combinations.hpp"

#include <utility>

namespace demcal::doe {

std::vector<std::vector<std::string>> cross_product(
    const std::vector<std::vector<std::string>>& slots) {
  std::vector<std::vector<std::string>> result{{}};
  for (const auto& slot : slots) {
    std::vector<std::vector<std::string>> extended;
    extended.reserve(result.size() * slot.size());
    for (const auto& prefix : result) {
      for (const auto& choice : slot) {
        extended.push_back(prefix);
        extended.back().push_back(choice);
      }
    }
    result = std::move(extended);
  }
  return result;
}

}  // namespace demcal::doe
