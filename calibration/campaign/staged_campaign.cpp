#include "calibration/campaign/staged_campaign.hpp"

#include <chrono>
#include <optional>
#include <ostream>
#include <string>

#include "calibration/campaign/build_check.hpp"
#include "calibration/campaign/campaign_progress.hpp"
#include "calibration/campaign/optimizer_campaign.hpp"
#include "calibration/campaign/plan_runner.hpp"
#include "calibration/campaign/stages_store.hpp"
#include "db/store.hpp"
#include "db/trial_costs.hpp"
#include "kernel/common/input_error.hpp"

namespace demcal::calibration {

using nlohmann::json;

namespace {

// One combination's best point of a finished stage study, as the stages table keeps it.
struct BestPoint {
  ModelCombination models;
  InheritedPoint point;
  json as_json() const {
    return {{"models", models.to_json()}, {"point_id", point.point_id}, {"parameters", point.values}};
  }
};

ModelCombination models_of(const json& j) {
  return {j.value("normal", ""), j.value("tangential", ""), j.value("adhesion", ""), j.value("rolling", "")};
}

void refuse_other_studies(db::Store& store, const StagedStudy& staged) {
  if (const auto conflict = stages_store_conflict(db::stored_studies(store), staged))
    throw InputError(store.path() + ": holds the results of " + *conflict + "; give a new --db FILE");
}

struct StageRow {
  std::int64_t study_id = 0;
  bool finished = false;
  std::string staged_hash;  // of the version of the study of stages that started it
  std::vector<BestPoint> best;
};

std::optional<StageRow> stage_row(db::Store& store, const std::string& study_hash) {
  db::Statement q = store.connection().prepare(
      "SELECT st.study_id, st.status, st.best, st.staged_hash FROM stages AS st JOIN study AS s ON s.id = st.study_id "
      "WHERE s.hash = ?");
  q.bind_text(1, study_hash);
  if (!q.step()) return std::nullopt;
  StageRow row{q.column_int64(0), q.column_text(1) == "finished", q.column_text(3), {}};
  if (!q.column_is_null(2))
    for (const json& b : json::parse(q.column_text(2)))
      row.best.push_back({models_of(b["models"]),
                          {-1 /* set by the caller, which knows the stage */, b["point_id"].get<std::int64_t>(), b["parameters"].get<std::map<std::string, double>>()}});
  return row;
}

// Records the stage study (status running) before any of its trials exist, so that the store is
// known to belong to this study of stages from its first row on.
std::int64_t register_stage(db::Store& store, const StagedStudy& staged, std::size_t k, const Study& study,
                            const InheritedPoint& inherited) {
  const StageSpec& spec = staged.stages[k];
  std::int64_t id = 0;
  store.transaction([&] {
    id = store.ensure_study(study.name, study.json, study.hash);
    json taken = json::object();
    for (const std::string& name : spec.fix)
      if (const auto v = inherited.values.find(name); v != inherited.values.end()) taken["fix"][name] = v->second;
    for (const std::string& name : spec.start)
      if (const auto v = inherited.values.find(name); v != inherited.values.end()) taken["start"][name] = v->second;
    db::Statement q = store.connection().prepare(
        "INSERT INTO stages (staged_name, staged_hash, stage, position, study_id, from_stage, from_point_id, inherited, "
        "status) VALUES (?, ?, ?, ?, ?, ?, ?, ?, 'running') ON CONFLICT (study_id) DO NOTHING");
    q.bind_text(1, staged.name).bind_text(2, staged.hash).bind_text(3, spec.name).bind_int64(4, std::int64_t(k));
    q.bind_int64(5, id);
    if (inherited.stage >= 0) {
      q.bind_text(6, staged.stages[std::size_t(inherited.stage)].name);
      q.bind_int64(7, inherited.point_id);
    } else {
      q.bind_null(6).bind_null(7);
    }
    q.bind_text(8, taken.dump());
    q.run();
  });
  return id;
}

// Each combination's best point among the study's points: the first in the ranking with a complete
// trial, level 0 before the others.
std::vector<BestPoint> best_points(db::Store& store, std::int64_t study_id, const Study& study, int stage) {
  std::vector<BestPoint> out;
  for (const ModelCombination& c : study.combinations) {
    db::Statement q = store.connection().prepare(
        "SELECT r.point_id, r.parameters FROM ranking AS r JOIN points AS p ON p.id = r.point_id "
        "WHERE p.study_id = ? AND r.normal = ? AND r.tangential = ? AND r.adhesion = ? AND r.rolling = ? "
        "AND r.replicates > 0 ORDER BY (r.fidelity_level <> 0), r.rank LIMIT 1");
    q.bind_int64(1, study_id).bind_text(2, c.normal).bind_text(3, c.tangential).bind_text(4, c.adhesion);
    q.bind_text(5, c.rolling);
    if (!q.step()) continue;
    out.push_back({c, {stage, q.column_int64(0), json::parse(q.column_text(1)).get<std::map<std::string, double>>()}});
  }
  return out;
}

void mark_finished(db::Store& store, std::int64_t study_id, const std::vector<BestPoint>& best) {
  json list = json::array();
  for (const BestPoint& b : best) list.push_back(b.as_json());
  store.transaction([&] {
    db::Statement q = store.connection().prepare(
        "UPDATE stages SET status = 'finished', best = ?, updated_at = ((julianday('now') - 2440587.5) * 86400.0) "
        "WHERE study_id = ?");
    q.bind_text(1, list.dump()).bind_int64(2, study_id);
    q.run();
  });
}

// Trials of the store's other studies that have finished: a stage's max_trials counts its own.
std::int64_t finished_elsewhere(db::Store& store, std::int64_t study_id) {
  db::Statement q = store.connection().prepare(
      "SELECT count(*) FROM trials AS t JOIN points AS p ON p.id = t.point_id "
      "WHERE p.study_id <> ? AND t.status IN ('complete', 'failed', 'unstable')");
  q.bind_int64(1, study_id);
  return q.step() ? q.column_int64(0) : 0;
}

// The combination's best point in the first of the stages `from` (in their listed order) that has one.
const BestPoint* first_best(const std::vector<std::vector<BestPoint>>& best, const std::vector<int>& from,
                            const ModelCombination& combo) {
  for (int j : from)
    for (const BestPoint& e : best[std::size_t(j)])
      if (e.models == combo) return &e;
  return nullptr;
}

// Adds a stage study's run to the report; false (the report says why) when the campaign stops there.
bool stage_went_on(CampaignReport& r, const std::string& label, StagedReport& out) {
  out.campaign.ran += r.ran;
  if (r.end == CampaignEnd::finished && r.counts.pending + r.counts.running == 0) return true;
  r.ran = out.campaign.ran;
  r.message = label + ": " + r.message;
  out.campaign = r;
  return false;
}

}  // namespace

StagedReport run_staged_campaign(const StagedStudy& staged, const CampaignOptions& opt) {
  {
    db::Store store = db::Store::open(opt.db_path, db::OpenMode::create_or_open);
    check_resume_build(store, opt.build, opt.allow_version_change, opt.log);
    refuse_other_studies(store, staged);
  }
  std::ostream* log = opt.log;
  const auto started = std::chrono::steady_clock::now();
  std::vector<std::vector<BestPoint>> best(staged.stages.size());
  StagedReport out;
  for (std::size_t k = 0; k < staged.stages.size(); ++k) {
    const StageSpec& spec = staged.stages[k];
    const std::string label = "stage " + std::to_string(k + 1) + "/" + std::to_string(staged.stages.size()) + " '" +
                              spec.name + "'";
    std::vector<std::pair<Study, InheritedPoint>> studies;
    if (spec.from.empty()) {
      studies.push_back({spec.checked, {}});
    } else {
      for (const ModelCombination& combo : spec.checked.combinations) {
        const BestPoint* b = first_best(best, spec.from, combo);
        if (!b) {
          if (log)
            *log << "demcal run: " << label << ": skipped " << combo.text() << ": " << from_stages_text(staged, spec)
                 << " has no complete point of it\n";
          continue;
        }
        studies.push_back({stage_study(staged, k, combo, b->point), b->point});
      }
    }
    {
      std::vector<std::string> hashes;
      for (const auto& [study, inherited] : studies) hashes.push_back(study.hash);
      const db::Store store = db::Store::open(opt.db_path, db::OpenMode::read_only);
      check_earlier_stage_studies(store.path(), db::stored_studies(store), staged, k, hashes);
    }
    out.last_studies.clear();
    // A stage study that has run: its best point per combination into its stages row and to the
    // later stages.
    auto finish_stage_study = [&](db::Store& store, std::int64_t study_id, const Study& study) {
      const std::vector<BestPoint> found = best_points(store, study_id, study, int(k));
      mark_finished(store, study_id, found);
      best[k].insert(best[k].end(), found.begin(), found.end());
    };
    // An optimizer stage's studies (one per combination) search at once, sharing the jobs; so do a
    // design stage's, unless runs_combinations_side_by_side says they must run one after another.
    std::vector<std::pair<const Study*, std::int64_t>> to_search, to_design;
    for (auto& [study, inherited] : studies) {
      db::Store store = db::Store::open(opt.db_path, db::OpenMode::create_or_open);
      const std::optional<StageRow> row = stage_row(store, study.hash);
      if (row && row->finished) {
        if (log) *log << "demcal run: " << label << " (" << study.name << "): finished in an earlier run, not run again\n";
        for (BestPoint b : row->best) {
          b.point.stage = int(k);
          best[k].push_back(b);
        }
        out.last_studies.push_back(row->study_id);
        continue;
      }
      // Started by an earlier version of the study of stages: its points keep that version's hash.
      if (row) study.staged_hash = row->staged_hash;
      const std::int64_t study_id = register_stage(store, staged, k, study, inherited);
      out.last_studies.push_back(study_id);
      if (log) {
        *log << "demcal run: " << label;
        if (inherited.stage >= 0) {
          *log << ", " << study.combinations.front().text() << ", from point " << inherited.point_id << " of stage '"
               << staged.stages[std::size_t(inherited.stage)].name << "':";
          // A listed parameter the point's stage does not have keeps this stage's own value or range.
          for (const std::string& name : spec.fix)
            if (const auto v = inherited.values.find(name); v != inherited.values.end())
              *log << " " << name << " = " << v->second << " (fixed)";
          for (const std::string& name : spec.start)
            if (const auto v = inherited.values.find(name); v != inherited.values.end())
              *log << " " << name << " = " << v->second << " (start)";
        }
        *log << '\n';
      }
      if (study.optimizer) {
        to_search.push_back({&study, study_id});
        continue;
      }
      if (!spec.from.empty() && runs_combinations_side_by_side(study)) {
        to_design.push_back({&study, study_id});
        continue;
      }
      if (study.budget.max_trials) *study.budget.max_trials += finished_elsewhere(store, study_id);
      CampaignReport r = run_campaign(study, opt);
      if (!stage_went_on(r, label, out)) return out;
      finish_stage_study(store, study_id, study);
    }
    if (!to_design.empty()) {
      std::vector<Plan> plans;
      plans.reserve(to_design.size());
      std::vector<StudyPlan> runs;
      for (const auto& [study, id] : to_design) {
        plans.push_back(plan_campaign(*study));
        runs.push_back({study, &plans.back()});
      }
      CampaignReport r = run_plans(runs, opt);
      if (!stage_went_on(r, label, out)) return out;
      db::Store store = db::Store::open(opt.db_path, db::OpenMode::create_or_open);
      for (const auto& [study, id] : to_design) finish_stage_study(store, id, *study);
    }
    if (!to_search.empty()) {
      std::vector<OptimizerSearch> searches;
      for (const auto& [study, id] : to_search)
        for (const ModelCombination& combo : study->combinations) searches.push_back({study, combo});
      CampaignReport r = run_optimizer_searches(searches, opt);
      if (!stage_went_on(r, label, out)) return out;
      db::Store store = db::Store::open(opt.db_path, db::OpenMode::create_or_open);
      for (const auto& [study, id] : to_search) finish_stage_study(store, id, *study);
    }
  }
  const db::Store store = db::Store::open(opt.db_path, db::OpenMode::read_only);
  out.campaign.end = CampaignEnd::finished;
  out.campaign.counts = store.trial_counts();
  out.campaign.message = "finished " + std::to_string(staged.stages.size()) + " stage(s): " +
                         std::to_string(out.campaign.counts.complete) + " complete, " +
                         std::to_string(out.campaign.counts.failed) + " failed, " +
                         std::to_string(out.campaign.counts.unstable) + " unstable trial(s), " +
                         std::to_string(out.campaign.ran) + " run now, in " + clock_text(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  return out;
}

}  // namespace demcal::calibration
