#pragma once
// A number as the watchdog's and other run messages print it: 4 significant digits, %g style.
#include <sstream>
#include <string>

namespace demcal {

inline std::string format_g(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v;
  return o.str();
}

}  // namespace demcal
