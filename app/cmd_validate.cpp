#include <iostream>

#include "app/commands.hpp"
#include "calibration/study/plan.hpp"
#include "calibration/study/scene_runner.hpp"
#include "calibration/study/stages.hpp"
#include "calibration/study/study.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/json/json_reader.hpp"

namespace demcal::app {

namespace {

// A scene file has a top-level "test" (the scene it is) and no "tests" (the scenes of a study).
bool is_scene_file(const nlohmann::json& root) {
  return root.is_object() && root.contains("test") && !root.contains("tests");
}

// Points, trials and the search of one study, for people.
void describe(const calibration::Study& study);

}  // namespace

int validate(const Args& args) {
  if (args.size() != 1) throw InputError("usage: demcal validate STUDY.json | SCENE.json");
  const nlohmann::json root = JsonReader::parse_file(args[0]);
  if (is_scene_file(root)) {
    calibration::check_scene(root, args[0]);
    std::cout << args[0] << ": scene '" << root["test"].get<std::string>() << "' reads as valid\n";
    return 0;
  }
  if (calibration::is_staged_study(root)) {
    const calibration::StagedStudy staged = calibration::read_staged_study(root, args[0]);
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
    return 0;
  }
  const calibration::Study study = calibration::read_study(root, args[0]);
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

}  // namespace

}  // namespace demcal::app
