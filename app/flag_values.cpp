#include "app/flag_values.hpp"

#include <exception>

#include "kernel/common/input_error.hpp"

namespace demcal::app {

int positive_flag(const std::vector<std::string>& args, std::size_t& k, const std::string& flag) {
  if (k + 1 >= args.size()) throw InputError(flag + ": expected a number after it");
  const std::string& v = args[++k];
  try {
    std::size_t used = 0;
    const int n = std::stoi(v, &used);
    if (used == v.size() && n >= 1) return n;
  } catch (const std::exception&) {
  }
  throw InputError(flag + ": expected a whole number >= 1, got '" + v + "'");
}

}  // namespace demcal::app
