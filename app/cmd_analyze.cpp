// demcal analyze DB: main effects, response surfaces and Sobol indices of a campaign's stored
// measurements (calibration/analysis/analysis.hpp), or with --speed-error the cost and error of each
// fidelity level (calibration/analysis/speed_error.hpp). A study with conditions adds each condition's
// calibrated values and the relation across them (calibration/analysis/condition_analysis.hpp; alone
// with --conditions). Opens the store read-only, so it can run while a campaign is still writing.
#include <iostream>

#include "app/commands.hpp"
#include "calibration/analysis/analysis.hpp"
#include "calibration/analysis/condition_analysis.hpp"
#include "calibration/analysis/speed_error.hpp"
#include "db/store.hpp"
#include "kernel/common/input_error.hpp"

namespace demcal::app {

namespace {

constexpr const char* kUsage = "usage: demcal analyze DB [--json] [--speed-error [--max-error FRACTION] | --conditions]";

double fraction_flag(const Args& args, std::size_t& k) {
  if (k + 1 >= args.size()) throw InputError(std::string("--max-error: expected a fraction after it, e.g. 0.05; ") + kUsage);
  const std::string& v = args[++k];
  try {
    std::size_t used = 0;
    const double x = std::stod(v, &used);
    if (used == v.size() && x >= 0 && x < 1e300) return x;
  } catch (const std::exception&) {
  }
  throw InputError("--max-error: expected a fraction >= 0 (0.05 is 5 %), got '" + v + "'");
}

}  // namespace

int analyze(const Args& args) {
  std::string path;
  bool json = false, speed_error = false, max_error_given = false, conditions = false;
  double max_error = 0.05;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    if (a == "--json")
      json = true;
    else if (a == "--speed-error")
      speed_error = true;
    else if (a == "--conditions")
      conditions = true;
    else if (a == "--max-error") {
      max_error = fraction_flag(args, k);
      max_error_given = true;
    } else if (path.empty() && !a.starts_with("--"))
      path = a;
    else
      throw InputError(std::string(kUsage) + "; unexpected '" + a + "'");
  }
  if (path.empty()) throw InputError(kUsage);
  if (max_error_given && !speed_error) throw InputError(std::string("--max-error goes with --speed-error; ") + kUsage);
  const db::Store store = db::Store::open(path, db::OpenMode::read_only);
  if (speed_error) {
    const calibration::SpeedErrorAnalysis analysis = calibration::speed_error_of_store(store, max_error);
    if (json)
      std::cout << calibration::to_json(analysis).dump(2) << '\n';
    else
      calibration::print_speed_error(std::cout, analysis);
    return 0;
  }
  if (conditions && speed_error) throw InputError(std::string("--conditions and --speed-error are two analyses; ") + kUsage);
  const std::vector<calibration::ConditionRelation> relations = calibration::analyze_conditions(store);
  if (conditions) {
    if (json) {
      std::cout << calibration::to_json(relations).dump(2) << '\n';
    } else if (relations.empty()) {
      std::cout << "no study in " << path << " has conditions\n";
    } else {
      calibration::print_condition_relations(std::cout, relations);
    }
    return 0;
  }
  const calibration::Analysis analysis = calibration::analyze_store(store);
  if (json) {
    std::cout << calibration::to_json(analysis).dump(2) << '\n';
  } else {
    calibration::print_analysis(std::cout, analysis);
    calibration::print_condition_relations(std::cout, relations);
  }
  return 0;
}

}  // namespace demcal::app
