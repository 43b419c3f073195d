#pragma once
// A number as the watchdog's and other run messages print it: 4 significant digits, %g style.
#include <sstream>
#include <string>

namespace demcal {

// A number with `digits` significant digits, %g style: what tables and progress lines print.
inline std::string format_significant(double v, int digits) {
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}

inline std::string format_g(double v) { return format_significant(v, 4); }

}  // namespace demcal
