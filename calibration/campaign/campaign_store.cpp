#include "calibration/campaign/campaign_store.hpp"

#include "calibration/scoring/scoring.hpp"
#include "kernel/common/input_error.hpp"

namespace demcal::calibration {

std::map<std::int64_t, std::size_t> enqueue_plan(db::Store& store, const Study& study, const Plan& plan) {
  {
    // A stage of a study of stages shares the store with the other stages' studies, of this version
    // of it or of earlier ones (which the staged campaign has checked: stages_store.hpp).
    db::Statement q = store.connection().prepare(
        "SELECT s.name, s.hash FROM study AS s WHERE NOT EXISTS "
        "(SELECT 1 FROM stages AS st WHERE st.study_id = s.id AND st.staged_name = ? AND ? <> '')");
    q.bind_text(1, study.staged_name).bind_text(2, study.staged_hash);
    while (q.step())
      if (q.column_text(1) != study.hash)
        throw InputError(store.path() + ": holds the results of another study ('" + q.column_text(0) +
                         "', or an earlier version of this one); give a new --db FILE");
  }
  std::map<std::int64_t, std::size_t> index;
  store.transaction([&] {
    const std::int64_t study_id = store.ensure_study(study.name, study.json, study.hash);
    std::vector<std::int64_t> ids;
    for (std::size_t i = 0; i < plan.points.size(); ++i) {
      const PlannedPoint& p = plan.points[i];
      db::PointRecord rec;
      rec.hash = p.hash;
      rec.normal = p.models.normal;
      rec.tangential = p.models.tangential;
      rec.adhesion = p.models.adhesion;
      rec.rolling = p.models.rolling;
      rec.parameters = p.parameters_json();
      rec.fidelity_level = p.fidelity_level;
      ids.push_back(store.ensure_point(study_id, rec));
      index[ids.back()] = i;
    }
    for (const PlannedTrial& t : plan.trials) store.ensure_trial(ids[t.point], t.replicate, plan.points[t.point].fidelity_level, t.seed, t.hash);
  });
  return index;
}

namespace {

std::string scene_label(const Study& study) {
  std::string out;
  for (const TestSpec& t : study.tests)
    out += (out.empty() ? "" : "; ") + t.scene.value("test", std::string("?")) + ":" + t.file;
  return out;
}

}  // namespace

void write_outcome(db::Store& store, const Study& study, const PlannedPoint& point, const db::TrialRecord& trial,
                   const TrialOutcome& outcome, const db::BuildStamp& build) {
  std::vector<TrialMeasurements> finished;
  for (const db::TrialDetail& d : store.show_point(trial.point_id).trials) {
    const db::TrialStatus s = d.trial.status;
    if (d.trial.id == trial.id || s == db::TrialStatus::pending || s == db::TrialStatus::running) continue;
    TrialMeasurements m;
    m.status = s;
    m.wall_seconds = d.trial.wall_seconds.value_or(0.0);
    for (const db::StoredMeasurement& v : d.measurements)
      if (v.value) m.values[v.name] = *v.value;
    finished.push_back(std::move(m));
  }
  finished.push_back({outcome.status, outcome.wall_seconds, outcome.measurements});
  const PointScores scores = score_point(study, finished);

  db::TrialResult r;
  r.trial_id = trial.id;
  r.status = outcome.status;
  r.reason = outcome.reason;
  r.wall_seconds = outcome.wall_seconds;
  r.particles = outcome.particles;
  r.steps = outcome.steps;
  r.cpu_seconds = outcome.cpu_seconds;
  r.particle_steps = outcome.particle_steps;
  r.resolved_parameters = {{"models", point.models.to_json()}, {"parameters", point.parameters_json()}};
  if (study.fidelity) {
    const FidelityLevel& level = study.fidelity->levels.at(std::size_t(point.fidelity_level));
    r.resolved_parameters["fidelity"] = {{"level", point.fidelity_level}, {"name", level.name}, {"as_written", level.json}};
  }
  r.scene = scene_label(study);
  for (const auto& [name, v] : outcome.measurements) r.measurements.push_back({name, v});
  r.series = outcome.series;
  r.build = build;
  store.finish_trial_with_scores(r, scores.scores, scores.summary);
}

}  // namespace demcal::calibration
