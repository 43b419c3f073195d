#include "calibration/study/displacement_csv.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "kernel/common/input_error.hpp"

namespace demcal::calibration {

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  std::size_t used = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == s.size() && std::isfinite(v);
}

}  // namespace

std::vector<MarkerDisplacement> read_marker_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the marker displacement file");
  std::vector<MarkerDisplacement> rows;
  std::set<int> seen;
  bool header = false;
  int number = 0;
  for (std::string raw; std::getline(in, raw);) {
    ++number;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    const auto cells = split(line);
    if (!header) {
      if (cells.size() != 3 || cells[0] != "marker" || (cells[1] != "dx_m" && cells[1] != "dx") ||
          (cells[2] != "dy_m" && cells[2] != "dy"))
        throw InputError(where + "expected the header 'marker,dx_m,dy_m', got '" + line + "'");
      header = true;
      continue;
    }
    double m = 0, dx = 0, dy = 0;
    if (cells.size() != 3 || !parse_number(cells[0], m) || m < 1 || m != std::floor(m) || !parse_number(cells[1], dx) ||
        !parse_number(cells[2], dy))
      throw InputError(where + "expected marker,dx,dy with a positive integer marker and two numbers [m], got '" + line + "'");
    if (!seen.insert(int(m)).second) throw InputError(where + "marker " + cells[0] + " appears twice");
    rows.push_back({int(m), dx, dy});
  }
  if (!header) throw InputError(path + ": empty; expected the header 'marker,dx_m,dy_m' and one line per marker");
  if (rows.empty()) throw InputError(path + ": no marker lines after the header");
  return rows;
}

std::vector<Target> marker_targets(const std::vector<MarkerDisplacement>& rows, const std::string& prefix, double tolerance) {
  std::vector<Target> out;
  for (const auto& r : rows)
    for (const auto& [axis, v] : {std::pair{"dx", r.dx}, std::pair{"dy", r.dy}}) {
      Target t;
      t.name = t.measurement = prefix + "." + std::to_string(r.marker) + "." + axis;
      t.value = v;
      t.tolerance = tolerance;
      out.push_back(t);
    }
  return out;
}

}  // namespace demcal::calibration
