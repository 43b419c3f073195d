// A trial request and its outcome survive their JSON text exactly: a trial run from the text gives
// the bits of the trial run from the study, which is what lets an MPI worker stand in for a thread.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "calibration/campaign/trial_wire.hpp"
#include "calibration/study/plan.hpp"
#include "kernel/common/input_error.hpp"
#include "study_fixture.hpp"

namespace demcal::calibration {
namespace {

using nlohmann::json;
using testing::tiny_study;

TEST(TrialWire, ATrialRunFromItsJsonTextGivesTheSameOutcome) {
  const Study s = read_study(tiny_study(), "study.json");
  const Plan plan = plan_campaign(s);
  // 0.1 + 0.2 is 0.30000000000000004: a writer that rounds to fewer digits would change it.
  PlannedPoint p = plan.points[1];
  p.values["friction"] = 0.1 + 0.2;
  const TrialRequest direct = trial_request(s, p, 1, 7);
  const TrialRequest carried = request_from_json(json::parse(request_to_json(direct).dump()));
  ASSERT_EQ(carried.tests.size(), 1u);
  EXPECT_EQ(carried.tests[0].scene, direct.tests[0].scene);
  EXPECT_EQ(carried.tests[0].scene["interactions"][0]["friction"].get<double>(), 0.1 + 0.2);
  TrialOutcome a = run_trial_request(direct), b = run_trial_request(carried);
  ASSERT_EQ(a.status, db::TrialStatus::complete) << a.reason;
  a.wall_seconds = b.wall_seconds = 0;
  a.cpu_seconds = b.cpu_seconds = std::nullopt;
  EXPECT_EQ(outcome_to_json(a).dump(), outcome_to_json(b).dump());
  const TrialOutcome back = outcome_from_json(json::parse(outcome_to_json(a).dump()));
  EXPECT_EQ(back.measurements, a.measurements);  // exact doubles
  EXPECT_EQ(back.steps, a.steps);
  EXPECT_EQ(back.series.size(), a.series.size());
}

TEST(TrialWire, NonFiniteMeasurementsTravelAsStrings) {
  TrialOutcome o;
  o.status = db::TrialStatus::unstable;
  o.reason = "watchdog";
  o.measurements = {{"a", std::numeric_limits<double>::quiet_NaN()},
                    {"b", std::numeric_limits<double>::infinity()},
                    {"c", -std::numeric_limits<double>::infinity()},
                    {"d", 1.0 / 3.0}};
  const json j = outcome_to_json(o);
  EXPECT_EQ(j["measurements"], json::parse(R"({"a": "nan", "b": "inf", "c": "-inf", "d": 0.3333333333333333})"));
  const TrialOutcome back = outcome_from_json(json::parse(j.dump()));
  EXPECT_EQ(back.status, db::TrialStatus::unstable);
  EXPECT_EQ(back.reason, "watchdog");
  EXPECT_TRUE(std::isnan(back.measurements.at("a")));
  EXPECT_EQ(back.measurements.at("b"), std::numeric_limits<double>::infinity());
  EXPECT_EQ(back.measurements.at("c"), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(back.measurements.at("d"), 1.0 / 3.0);
  EXPECT_FALSE(back.cpu_seconds);
}

TEST(TrialWire, ARequestWithoutThreadsIsRefusedByName) {
  try {
    request_from_json(json::parse(R"({"tests": []})"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "trial request: missing \"threads\"");
  }
}

TEST(TrialWire, APatchErrorTravelsAndFailsTheTrialThere) {
  const Study s = read_study(tiny_study(), "study.json");
  TrialRequest r = trial_request(s, plan_campaign(s).points[0], 1, 7);
  r.tests[0].scene = nullptr;
  r.tests[0].error = "/interactions/0/friction: no such member";
  const TrialOutcome out = run_trial_request(request_from_json(json::parse(request_to_json(r).dump())));
  EXPECT_EQ(out.status, db::TrialStatus::failed);
  EXPECT_EQ(out.reason, "/interactions/0/friction: no such member");
}

}  // namespace
}  // namespace demcal::calibration
