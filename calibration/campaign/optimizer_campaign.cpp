#include "calibration/campaign/optimizer_campaign.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "calibration/campaign/build_check.hpp"
#include "calibration/campaign/campaign_budget.hpp"
#include "calibration/campaign/campaign_progress.hpp"
#include "calibration/campaign/campaign_store.hpp"
#include "calibration/campaign/worker_pool.hpp"
#include "calibration/optimizers/optimizer_ceres.hpp"
#include "calibration/optimizers/optimizer_nlopt.hpp"
#include "calibration/scoring/scoring.hpp"
#include "calibration/study/content_hash.hpp"
#include "calibration/study/plan.hpp"
#include "db/store.hpp"

namespace demcal::calibration {

double target_residual(const Target& t, double mean) {
  if (t.value) {
    if (t.tolerance && *t.tolerance > 0) return (mean - *t.value) / *t.tolerance;
    const double scale = std::abs(*t.value) > 0 ? std::abs(*t.value) : 1.0;
    return (mean - *t.value) / scale;
  }
  if (mean >= *t.low && mean <= *t.high) return 0.0;
  const double half = 0.5 * (*t.high - *t.low);
  const double edge = mean < *t.low ? *t.low : *t.high;
  return (mean - edge) / (half > 0 ? half : 1.0);
}

namespace {

std::string number_text(double v, int precision) {
  std::ostringstream o;
  o << std::setprecision(precision) << v;
  return o.str();
}

std::string combination_text(const ModelCombination& c) {
  return c.normal + " " + c.tangential + " " + c.adhesion + " " + c.rolling;
}

bool uses_gradient(const std::string& method) {
  return method == "ceres" || method.starts_with("nlopt:LD_") || method.starts_with("nlopt:GD_");
}

// What every combination's evaluator shares: the store (this thread is its only writer), the
// workers, the budget and the progress display.
struct Campaign {
  const Study& study;
  const CampaignOptions& options;
  db::Store& store;
  WorkerPool& pool;
  const BudgetClock& budget;
  CampaignProgress& progress;
  std::string tests_hash;
  std::string worker;
  std::int64_t finished = 0;  // finished trials in the store
  std::int64_t ran = 0;       // trials run by this call
  std::string stop_reason;    // set when an evaluator refused to go on
  bool interrupted = false;
};

// Each point an optimiser asks for becomes a design point (+ replicates); points whose trials
// are all finished are answered from the store, the rest are run on the workers in one batch.
class StoreEvaluator : public Evaluator {
 public:
  StoreEvaluator(Campaign& c, const ModelCombination& combo)
      : c_(c), combo_(combo), seed_key_(content_hash({{"tests", c.tests_hash}, {"models", combo.to_json()}})) {}

  std::optional<std::vector<Evaluation>> evaluate(const std::vector<Eigen::VectorXd>& units) override {
    const auto ranges = c_.study.range_parameters();
    Plan batch;
    for (const Eigen::VectorXd& u : units) {
      Eigen::VectorXd values(u.size());
      for (Eigen::Index k = 0; k < u.size(); ++k) values[k] = ranges[std::size_t(k)]->range.to_value(u[k]);
      batch.points.push_back(plan_point(c_.study, combo_, values, c_.tests_hash));
      for (PlannedTrial& t : plan_trials(c_.study, batch.points.back(), batch.points.size() - 1, seed_key_))
        batch.trials.push_back(std::move(t));
    }
    std::vector<std::int64_t> ids(batch.points.size());
    for (const auto& [id, index] : enqueue_plan(c_.store, c_.study, batch)) ids[index] = id;

    std::vector<TrialTask> to_run;
    for (std::size_t i = 0; i < ids.size(); ++i)
      for (const db::TrialDetail& d : c_.store.show_point(ids[i]).trials)
        if (d.trial.status == db::TrialStatus::pending || d.trial.status == db::TrialStatus::running)
          to_run.push_back({d.trial, batch.points[i]});
    if (!to_run.empty() && !run(to_run)) return std::nullopt;

    std::vector<Evaluation> out;
    for (std::size_t i = 0; i < ids.size(); ++i) out.push_back(stored_evaluation(ids[i]));
    return out;
  }

  std::string stop_reason() const override { return c_.stop_reason; }

 private:
  // Runs the batch's trials; false (nothing run) when a signal or the budget says stop.
  bool run(const std::vector<TrialTask>& tasks) {
    if (c_.options.stop && c_.options.stop->load()) {
      c_.interrupted = true;
      c_.stop_reason = "interrupted";
      return false;
    }
    // The whole batch or nothing: an optimiser cannot use half a gradient.
    const std::string budget = c_.budget.exhausted(c_.finished + std::int64_t(tasks.size()) - 1);
    if (!budget.empty()) {
      c_.stop_reason = "budget reached (" + budget + ")";
      return false;
    }
    for (const TrialTask& t : tasks)
      c_.pool.tasks.push({c_.store.claim_trial(t.trial.id, c_.worker, 24 * 3600.0, db::unix_now()), t.point});
    // Trials already handed out finish and are stored even when a signal arrives meanwhile; the
    // next evaluate() sees the signal.
    for (std::size_t left = tasks.size(); left > 0;) {
      auto done = c_.pool.done.pop_for(std::chrono::milliseconds(200));
      if (!done) continue;
      --left;
      write_outcome(c_.store, c_.study, done->task.point, done->task.trial, done->outcome, c_.options.build);
      ++c_.finished;
      ++c_.ran;
      const auto best = c_.store.study_ranking(c_.study.hash, 1);
      c_.progress.trial_done(done->task.trial, done->outcome,
                             best.empty() ? std::nullopt : std::optional<db::RankingRow>(best[0]));
    }
    return true;
  }

  // The point's objective and residuals from its stored trials, exactly as a replay sees them.
  Evaluation stored_evaluation(std::int64_t point_id) const {
    std::vector<TrialMeasurements> trials;
    std::string reason;
    for (const db::TrialDetail& d : c_.store.show_point(point_id).trials) {
      TrialMeasurements m;
      m.status = d.trial.status;
      m.wall_seconds = d.trial.wall_seconds.value_or(0.0);
      for (const db::StoredMeasurement& v : d.measurements)
        if (v.value) m.values[v.name] = *v.value;
      if (m.status != db::TrialStatus::complete && reason.empty())
        reason = std::string(db::to_string(m.status)) + (d.trial.reason.empty() ? "" : ": " + d.trial.reason);
      trials.push_back(std::move(m));
    }
    Evaluation e;
    e.point_id = point_id;
    const PointScores scores = score_point(c_.study, trials);
    const auto means = replicate_means(trials);
    e.residuals.resize(Eigen::Index(c_.study.targets.size()));
    for (std::size_t k = 0; k < c_.study.targets.size(); ++k) {
      const Target& t = c_.study.targets[k];
      const auto it = means.find(t.measurement);
      if (it == means.end()) {
        e.reason = reason.empty() ? "no finite value of " + t.measurement : reason;
        e.residuals.resize(0);
        return e;
      }
      e.residuals[Eigen::Index(k)] = target_residual(t, it->second);
    }
    e.objective = scores.summary.objective;
    if (!e.objective) e.reason = reason.empty() ? "no objective" : reason;
    return e;
  }

  Campaign& c_;
  ModelCombination combo_;
  std::string seed_key_;  // common random numbers over the combination's points
};

// Physical value and standard error of each range parameter at a unit point: linear ranges scale
// by their width, log ranges by d x / d u = x ln(high / low) (first order).
struct ParameterReport {
  std::string name;
  double value = 0;
  std::optional<double> standard_error;
};

std::vector<ParameterReport> parameter_report(const Study& study, const OptimizerResult& r) {
  std::vector<ParameterReport> out;
  const auto ranges = study.range_parameters();
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    const doe::ParameterRange& range = ranges[k]->range;
    ParameterReport p;
    p.name = ranges[k]->name;
    p.value = range.to_value((*r.best_unit)[Eigen::Index(k)]);
    if (r.uncertainty.computed) {
      const double su = std::sqrt(std::max(0.0, r.uncertainty.unit_covariance(Eigen::Index(k), Eigen::Index(k))));
      const double slope = range.log_scale ? p.value * std::log(range.high / range.low) : range.high - range.low;
      p.standard_error = su * slope;
    }
    out.push_back(p);
  }
  return out;
}

Eigen::MatrixXd correlation(const Eigen::MatrixXd& c) {
  Eigen::MatrixXd r = c;
  for (Eigen::Index i = 0; i < c.rows(); ++i)
    for (Eigen::Index j = 0; j < c.cols(); ++j) {
      const double d = std::sqrt(c(i, i) * c(j, j));
      r(i, j) = d > 0 ? c(i, j) / d : (i == j ? 1.0 : 0.0);
    }
  return r;
}

db::OptimizerRunRecord run_record(const Study& study, const ModelCombination& combo, const OptimizerResult& r) {
  db::OptimizerRunRecord rec;
  rec.normal = combo.normal;
  rec.tangential = combo.tangential;
  rec.adhesion = combo.adhesion;
  rec.rolling = combo.rolling;
  rec.method = study.optimizer->method;
  rec.status = r.status;
  rec.message = r.message;
  rec.evaluations = r.evaluations;
  if (r.best_point_id > 0) rec.best_point_id = r.best_point_id;
  rec.best_objective = r.best_objective;
  nlohmann::json history = nlohmann::json::array();
  for (const HistoryEntry& h : r.history) {
    nlohmann::json e = {{"point_id", h.point_id}, {"value", h.value}, {"penalty", h.penalty}};
    if (!h.reason.empty()) e["reason"] = h.reason;
    history.push_back(e);
  }
  rec.result["history"] = history;
  nlohmann::json names = nlohmann::json::array();
  for (const Parameter* p : study.range_parameters()) names.push_back(p->name);
  rec.result["parameters"] = names;
  if (r.best_unit) {
    nlohmann::json best = nlohmann::json::object(), errors = nlohmann::json::object();
    for (const ParameterReport& p : parameter_report(study, r)) {
      best[p.name] = p.value;
      if (p.standard_error) errors[p.name] = *p.standard_error;
    }
    rec.result["best"] = best;
    if (r.uncertainty.computed) {
      rec.result["standard_errors"] = errors;
      const Eigen::MatrixXd corr = correlation(r.uncertainty.unit_covariance);
      nlohmann::json rows = nlohmann::json::array();
      for (Eigen::Index i = 0; i < corr.rows(); ++i) {
        nlohmann::json row = nlohmann::json::array();
        for (Eigen::Index j = 0; j < corr.cols(); ++j) row.push_back(corr(i, j));
        rows.push_back(row);
      }
      rec.result["correlation"] = rows;
    }
  }
  if (study.optimizer->method == "ceres" && !r.uncertainty.computed)
    rec.result["uncertainty"] = r.uncertainty.message;
  return rec;
}

// The lines printed at the end of the run for one combination.
std::vector<std::string> summary_lines(const Study& study, const ModelCombination& combo, const OptimizerResult& r) {
  std::vector<std::string> lines;
  std::ostringstream head;
  head << "demcal run: " << study.optimizer->method << " on " << combination_text(combo) << ": " << r.status
       << " after " << r.evaluations << " evaluation(s) (" << r.message << ")";
  lines.push_back(head.str());
  if (!r.best_unit) {
    lines.push_back("  no evaluation succeeded");
    return lines;
  }
  std::ostringstream best;
  best << "  best: point " << r.best_point_id << ", objective " << number_text(*r.best_objective, 4) << ":";
  for (const ParameterReport& p : parameter_report(study, r)) best << ' ' << p.name << " = " << number_text(p.value, 6);
  lines.push_back(best.str());
  const int penalties = int(std::count_if(r.history.begin(), r.history.end(), [](const HistoryEntry& h) { return h.penalty; }));
  if (penalties > 0) lines.push_back("  " + std::to_string(penalties) + " failed evaluation(s) given a penalty");
  if (study.optimizer->method != "ceres") return lines;
  if (!r.uncertainty.computed) {
    lines.push_back("  standard errors " + r.uncertainty.message);
    return lines;
  }
  lines.push_back("  standard errors (each target's tolerance taken as its measurement's standard deviation) "
                  "and correlations:");
  const auto report = parameter_report(study, r);
  const Eigen::MatrixXd corr = correlation(r.uncertainty.unit_covariance);
  std::ostringstream header;
  header << "  " << std::left << std::setw(24) << "parameter" << std::setw(14) << "value" << std::setw(14)
         << "std error";
  for (const auto& p : report) header << std::setw(10) << p.name.substr(0, 9);
  lines.push_back(header.str());
  for (std::size_t i = 0; i < report.size(); ++i) {
    std::ostringstream row;
    row << "  " << std::left << std::setw(24) << report[i].name << std::setw(14) << number_text(report[i].value, 6)
        << std::setw(14) << number_text(*report[i].standard_error, 3);
    for (std::size_t j = 0; j < report.size(); ++j)
      row << std::setw(10) << number_text(corr(Eigen::Index(i), Eigen::Index(j)), 3);
    lines.push_back(row.str());
  }
  return lines;
}

}  // namespace

CampaignReport run_optimizer_campaign(const Study& study, const CampaignOptions& opt) {
  const OptimizerSpec& spec = *study.optimizer;
  db::Store store = db::Store::open(opt.db_path, db::OpenMode::create_or_open);
  check_resume_build(store, opt.build, opt.allow_version_change, opt.log);
  enqueue_plan(store, study, Plan{});  // refuses a store of another study, records this one
  const std::int64_t study_id = store.ensure_study(study.name, study.json, study.hash);
  const std::int64_t reset = store.reset_running_trials();

  const int dims = int(study.range_parameters().size());
  const int cores = campaign_cores(opt.cores);
  // No more workers than one batch has trials: the rest would only take cores from OpenMP.
  const int batch = study.replicates * (uses_gradient(spec.method) ? 2 * dims + 1 : 1);
  int jobs = opt.jobs > 0 ? opt.jobs : study.jobs > 0 ? study.jobs : cores;
  jobs = std::clamp(std::min(jobs, batch), 1, cores);
  const int threads = std::max(1, cores / jobs);

  const db::TrialCounts counts = store.trial_counts();
  const std::int64_t bound =
      std::int64_t(study.combinations.size()) * spec.max_evaluations * study.replicates;
  std::ostream* log = opt.log;
  if (log) {
    *log << "demcal run: " << study.name << ": " << spec.method << " over " << dims << " parameter(s), "
         << study.combinations.size() << " combination(s), at most " << spec.max_evaluations
         << " evaluation(s) x " << study.replicates << " replicate(s) each; " << counts.total()
         << " trial(s) already stored (replayed, not run again); " << jobs << " job(s) x " << threads
         << " thread(s); results in " << store.path() << '\n';
    if (reset > 0) *log << "demcal run: " << reset << " trial(s) left running by an earlier run will run again\n";
  }

  const BudgetClock budget(study);
  CampaignReport report;
  std::vector<std::string> summary;
  {
    CampaignProgress progress(log, opt.progress_bar, bound, counts,
                              std::max<std::int64_t>(0, bound - counts.total()) + counts.pending, true);
    WorkerPool pool(study, jobs, threads);
    Campaign c{study, opt, store, pool, budget, progress, tests_hash(study), worker_name(),
               counts.complete + counts.failed + counts.unstable, 0, {}, false};
    for (const ModelCombination& combo : study.combinations) {
      StoreEvaluator evaluator(c, combo);
      const OptimizerResult r =
          spec.method == "ceres"
              ? least_squares_ceres(spec, dims, int(study.targets.size()), evaluator)
              : minimise_nlopt(spec, dims, evaluator,
                               std::uint64_t(seed_from_hash(content_hash({{"study", study.hash},
                                                                          {"models", combo.to_json()}}))));
      store.write_optimizer_run(study_id, run_record(study, combo, r));
      for (const std::string& line : summary_lines(study, combo, r)) summary.push_back(line);
      if (!c.stop_reason.empty()) break;
    }
    report.ran = c.ran;
    progress.finish();
    if (c.interrupted) {
      report.end = CampaignEnd::interrupted;
      report.message = "interrupted; run the same command again to resume (stored evaluations are replayed)";
    } else if (!c.stop_reason.empty()) {
      report.end = CampaignEnd::budget;
      report.message = c.stop_reason + "; raise the budget and run again to resume";
    }
  }
  if (log)
    for (const std::string& line : summary) *log << line << '\n';
  report.counts = store.trial_counts();
  if (report.end == CampaignEnd::finished)
    report.message = "finished: " + std::to_string(report.counts.complete) + " complete, " +
                     std::to_string(report.counts.failed) + " failed, " + std::to_string(report.counts.unstable) +
                     " unstable trial(s), " + std::to_string(report.ran) + " run now, in " +
                     clock_text(budget.elapsed());
  return report;
}

}  // namespace demcal::calibration
