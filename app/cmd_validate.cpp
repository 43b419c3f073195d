#include <iostream>
#include <optional>

#include "app/commands.hpp"
#include "app/flag_values.hpp"
#include "app/plan_output.hpp"
#include "calibration/analysis/campaign_estimate.hpp"
#include "calibration/study/plan.hpp"
#include "calibration/study/scene_runner.hpp"
#include "calibration/study/stages.hpp"
#include "calibration/study/study.hpp"
#include "db/store.hpp"
#include "db/trial_costs.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/json/json_reader.hpp"

namespace demcal::app {

namespace {

// A scene file has a top-level "test" (the scene it is) and no "tests" (the scenes of a study).
bool is_scene_file(const nlohmann::json& root) {
  return root.is_object() && root.contains("test") && !root.contains("tests");
}

// Points, trials and the search of one study (or of each stage), for people.
void describe(const calibration::Study& study);
void describe(const calibration::StagedStudy& staged);

// `demcal validate STUDY.json --workers W ...`: the study's size, then its campaign's expected wall time.
int plan_campaign_of(const calibration::Study& study, calibration::PlanRequest plan, const std::string& db_path, bool json);
int plan_campaign_of(const calibration::StagedStudy& staged, calibration::PlanRequest plan, const std::string& db_path,
                     bool json);

}  // namespace

int validate(const Args& args) {
  const std::string usage =
      "usage: demcal validate STUDY.json [--workers W [--threads T] [--db STORE] [--json]] | SCENE.json";
  std::string file, db_path;
  calibration::PlanRequest request;
  bool planning = false, threads_given = false, json = false;
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (args[k] == "--workers") {
      request.workers = positive_flag(args, k, "--workers");
      planning = true;
    } else if (args[k] == "--threads") {
      request.threads = positive_flag(args, k, "--threads");
      threads_given = true;
    } else if (args[k] == "--db") {
      if (k + 1 >= args.size()) throw InputError("--db: expected a results store after it");
      db_path = args[++k];
    } else if (args[k] == "--json") {
      json = true;
    } else if (file.empty() && !args[k].starts_with("--")) {
      file = args[k];
    } else {
      throw InputError(usage + "; unexpected '" + args[k] + "'");
    }
  }
  if (file.empty()) throw InputError(usage);
  // The flags of a plan mean nothing without the number of workers it is for.
  if (!planning && (threads_given || !db_path.empty() || json))
    throw InputError(std::string(threads_given ? "--threads" : !db_path.empty() ? "--db" : "--json") +
                     ": plans a campaign: give --workers W too (" + usage + ")");

  const nlohmann::json root = JsonReader::parse_file(file);
  if (is_scene_file(root)) {
    if (planning) throw InputError(file + ": --workers plans the campaign of a study; this file is a scene");
    calibration::check_scene(root, file);
    std::cout << file << ": scene '" << root["test"].get<std::string>() << "' reads as valid\n";
    return 0;
  }
  if (calibration::is_staged_study(root)) {
    const calibration::StagedStudy staged = calibration::read_staged_study(root, file);
    if (planning) return plan_campaign_of(staged, request, db_path, json);
    describe(staged);
    return 0;
  }
  const calibration::Study study = calibration::read_study(root, file);
  if (planning) return plan_campaign_of(study, request, db_path, json);
  describe(study);
  std::cout << "study hash " << study.hash << '\n';
  return 0;
}

namespace {

void describe(const calibration::Study& study) {
  std::cout << study.name << ": " << study.tests.size() << " test scene(s)";
  if (!study.conditions.empty())
    std::cout << " (" << study.tests.size() / study.conditions.size() << " under each of " << study.conditions.size()
              << " condition(s))";
  std::cout << ", " << study.combinations.size()
            << " model combination(s), " << study.parameters.size() << " parameter(s) ("
            << study.range_parameters().size() << " with ranges), " << study.targets.size() << " target(s)"
            << (study.criterion ? ", angle-and-ratio criterion" : "") << '\n';
  for (const auto& skipped : study.skipped_combinations) std::cout << "skipped " << skipped << '\n';
  if (study.optimizer) {
    std::cout << "optimizer " << study.optimizer->method << ", at most " << study.optimizer->max_evaluations
              << " evaluations x " << study.replicates << " replicate(s) per combination\n";
  } else {
    const calibration::Plan plan = calibration::plan_campaign(study);
    const std::size_t per = plan.points.size() / std::max<std::size_t>(1, study.combinations.size());
    std::cout << "design " << (study.design ? study.design->type : std::string("none")) << ": " << per
              << " point(s) per combination, " << plan.points.size() << " point(s), " << plan.trials.size()
              << " trial(s) (" << study.replicates << " replicate(s))\n";
  }
}

void describe(const calibration::StagedStudy& staged) {
  std::cout << staged.name << ": " << staged.stages.size() << " stage(s)\n";
  for (const calibration::StageSpec& s : staged.stages) {
    std::cout << "stage '" << s.name << "': ";
    describe(s.checked);
    if (!s.from.empty()) {
      std::cout << "  from stage";
      if (s.from.size() > 1) std::cout << "s (the first holding the combination)";
      for (std::size_t i = 0; i < s.from.size(); ++i)
        std::cout << (i ? ", '" : " '") << staged.stages[std::size_t(s.from[i])].name << "'";
      std::cout << ", per combination:";
      for (const std::string& p : s.fix) std::cout << " fix " << p;
      for (const std::string& p : s.start) std::cout << " start " << p;
      std::cout << '\n';
    }
  }
  std::cout << "staged study hash " << staged.hash << '\n';
}

// The finished trials of the store at `path`, opened read-only (it may be a running campaign's),
// after checking that it holds `study`'s results; nullopt without a store.
template <class S, class Check>
std::optional<db::StoredCosts> costs_in(const std::string& path, const S& study, Check check) {
  if (path.empty()) return std::nullopt;
  const db::Store store = db::Store::open(path, db::OpenMode::read_only);
  check(path, db::stored_studies(store), study);
  return db::stored_costs(store);
}

template <class S>
int print_estimate(const S& study, const calibration::CampaignEstimate& e, const std::string& db_path, bool json) {
  if (json) {
    std::cout << plan_json(e, db_path).dump(2) << '\n';
    return 0;
  }
  describe(study);
  print_plan(std::cout, e, db_path);
  return 0;
}

int plan_campaign_of(const calibration::Study& study, calibration::PlanRequest plan, const std::string& db_path,
                     bool json) {
  const auto costs = costs_in(db_path, study, calibration::check_store_of_study);
  return print_estimate(study, calibration::estimate_campaign(study, costs ? &*costs : nullptr, plan), db_path, json);
}

int plan_campaign_of(const calibration::StagedStudy& staged, calibration::PlanRequest plan, const std::string& db_path,
                     bool json) {
  const auto costs = costs_in(db_path, staged, calibration::check_store_of_staged_study);
  return print_estimate(staged, calibration::estimate_staged_campaign(staged, costs ? &*costs : nullptr, plan), db_path,
                        json);
}

}  // namespace

}  // namespace demcal::app
