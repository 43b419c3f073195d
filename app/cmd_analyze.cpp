// demcal analyze DB: main effects, response surfaces and Sobol indices of a campaign's stored
// measurements (calibration/analysis.hpp). Opens the store read-only, so it can run while a
// campaign is still writing.
#include <iostream>

#include "app/commands.hpp"
#include "calibration/analysis.hpp"
#include "db/store.hpp"
#include "kernel/common/input_error.hpp"

namespace demcal::app {

int analyze(const Args& args) {
  std::string path;
  bool json = false;
  for (const std::string& a : args) {
    if (a == "--json")
      json = true;
    else if (path.empty() && !a.starts_with("--"))
      path = a;
    else
      throw InputError("usage: demcal analyze DB [--json]; unexpected '" + a + "'");
  }
  if (path.empty()) throw InputError("usage: demcal analyze DB [--json]");
  const db::Store store = db::Store::open(path, db::OpenMode::read_only);
  const calibration::Analysis analysis = calibration::analyze_store(store);
  if (json)
    std::cout << calibration::to_json(analysis).dump(2) << '\n';
  else
    calibration::print_analysis(std::cout, analysis);
  return 0;
}

}  // namespace demcal::app
