#include "calibration/campaign/optimizer_campaign.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <future>
#include <map>
#include <memory>
#include <stdexcept>
#include <thread>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "calibration/campaign/build_check.hpp"
#include "calibration/campaign/campaign_budget.hpp"
#include "calibration/campaign/campaign_progress.hpp"
#include "calibration/campaign/campaign_store.hpp"
#include "calibration/campaign/work_queue.hpp"
#include "calibration/campaign/worker_pool.hpp"
#include "calibration/optimizers/optimizer_ceres.hpp"
#include "calibration/optimizers/optimizer_nlopt.hpp"
#include "calibration/scoring/scoring.hpp"
#include "calibration/study/content_hash.hpp"
#include "calibration/study/plan.hpp"
#include "db/store.hpp"
#include "kernel/common/format.hpp"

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

// Each complete replicate's residuals on its own (those with every target's value), for the
// packing noise of a least-squares fit; empty with fewer than two.
std::vector<Eigen::VectorXd> replicate_residuals(const Study& study, const std::vector<TrialMeasurements>& trials) {
  std::vector<Eigen::VectorXd> out;
  for (const TrialMeasurements& m : trials) {
    if (m.status != db::TrialStatus::complete) continue;
    Eigen::VectorXd r(Eigen::Index(study.targets.size()));
    bool whole = true;
    for (std::size_t k = 0; k < study.targets.size() && whole; ++k) {
      const auto it = m.values.find(study.targets[k].measurement);
      whole = it != m.values.end() && std::isfinite(it->second);
      if (whole) r[Eigen::Index(k)] = target_residual(study.targets[k], it->second);
    }
    if (whole) out.push_back(std::move(r));
  }
  if (out.size() < 2) out.clear();
  return out;
}

// One point's objective and residuals from its stored trials, exactly as a replay sees them.
Evaluation stored_evaluation(const db::Store& store, const Study& study, std::int64_t point_id) {
  std::vector<TrialMeasurements> trials;
  std::string reason;
  for (const db::TrialDetail& d : store.show_point(point_id).trials) {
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
  const PointScores scores = score_point(study, trials);
  const auto means = replicate_means(trials);
  e.residuals.resize(Eigen::Index(study.targets.size()));
  for (std::size_t k = 0; k < study.targets.size(); ++k) {
    const Target& t = study.targets[k];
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
  e.replicate_residuals = replicate_residuals(study, trials);
  return e;
}

// A batch of points one optimiser asks for, waiting for the writer thread's answer.
struct EvaluationRequest {
  std::size_t search = 0;
  std::vector<Eigen::VectorXd> units;
  std::promise<std::optional<std::vector<Evaluation>>> answer;
};

// The optimiser side: each evaluate() hands its batch to the writer thread and waits, so that the
// optimisers of several combinations can search at once while one thread owns the store.
class QueuedEvaluator : public Evaluator {
 public:
  QueuedEvaluator(std::size_t search, WorkQueue<EvaluationRequest>& requests, const std::string& stop)
      : search_(search), requests_(requests), stop_(stop) {}
  std::optional<std::vector<Evaluation>> evaluate(const std::vector<Eigen::VectorXd>& units) override {
    EvaluationRequest r;
    r.search = search_;
    r.units = units;
    auto answer = r.answer.get_future();
    requests_.push(std::move(r));
    return answer.get();
  }
  // Read only after evaluate() returned nullopt, when the writer has set it and waits no more on it.
  std::string stop_reason() const override { return stop_; }

 private:
  std::size_t search_;
  WorkQueue<EvaluationRequest>& requests_;
  const std::string& stop_;
};

// The writer's view of one search while it runs.
struct SearchState {
  std::string tests_hash;
  std::string seed_key;  // common random numbers over the combination's points
  std::string stop_reason;
  std::optional<OptimizerResult> result;
  std::exception_ptr error;
  std::thread thread;
  std::atomic<bool> done{false};
};

// A request the writer has handed to the workers, and how many of its trials are still out.
struct OpenRequest {
  EvaluationRequest request;
  std::vector<std::int64_t> point_ids;
  std::size_t trials_out = 0;
};

// Physical value and standard error of each range parameter at a unit point: linear ranges scale
// by their width, log ranges by d x / d u = x ln(high / low) (first order).
struct ParameterReport {
  std::string name;
  double value = 0;
  std::optional<double> standard_error;          // the tolerances taken as the targets' standard deviations
  std::optional<double> scatter_standard_error;  // scaled by the fit's residual variance
  std::optional<double> packing_standard_error;  // what one packing alone moves it by (replicates)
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
      if (r.uncertainty.degrees_of_freedom > 0)
        p.scatter_standard_error = *p.standard_error * std::sqrt(r.uncertainty.residual_variance);
      if (r.uncertainty.replicates >= 2)
        p.packing_standard_error =
            std::sqrt(std::max(0.0, r.uncertainty.packing_covariance(Eigen::Index(k), Eigen::Index(k)))) * slope;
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
    nlohmann::json best = nlohmann::json::object(), errors = nlohmann::json::object(),
                   scatter_errors = nlohmann::json::object(), packing_errors = nlohmann::json::object();
    for (const ParameterReport& p : parameter_report(study, r)) {
      best[p.name] = p.value;
      if (p.standard_error) errors[p.name] = *p.standard_error;
      if (p.scatter_standard_error) scatter_errors[p.name] = *p.scatter_standard_error;
      if (p.packing_standard_error) packing_errors[p.name] = *p.packing_standard_error;
    }
    rec.result["best"] = best;
    if (r.uncertainty.computed) {
      rec.result["standard_errors"] = errors;
      if (r.uncertainty.degrees_of_freedom > 0) {
        rec.result["standard_errors_from_scatter"] = scatter_errors;
        rec.result["residual_variance"] = r.uncertainty.residual_variance;
        rec.result["degrees_of_freedom"] = r.uncertainty.degrees_of_freedom;
      }
      if (r.uncertainty.replicates >= 2) {
        rec.result["standard_errors_one_packing"] = packing_errors;
        rec.result["packing_replicates"] = r.uncertainty.replicates;
      }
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
  head << "demcal run: " << study.optimizer->method << " on " << combo.text() << ": " << r.status
       << " after " << r.evaluations << " evaluation(s) (" << r.message << ")";
  lines.push_back(head.str());
  if (!r.best_unit) {
    lines.push_back("  no evaluation succeeded");
    return lines;
  }
  std::ostringstream best;
  best << "  best: point " << r.best_point_id << ", objective " << format_significant(*r.best_objective, 4) << ":";
  for (const ParameterReport& p : parameter_report(study, r)) best << ' ' << p.name << " = " << format_significant(p.value, 6);
  lines.push_back(best.str());
  const int penalties = int(std::count_if(r.history.begin(), r.history.end(), [](const HistoryEntry& h) { return h.penalty; }));
  if (penalties > 0) lines.push_back("  " + std::to_string(penalties) + " failed evaluation(s) given a penalty");
  if (study.optimizer->method != "ceres") return lines;
  if (!r.uncertainty.computed) {
    lines.push_back("  standard errors " + r.uncertainty.message);
    return lines;
  }
  const bool scatter = r.uncertainty.degrees_of_freedom > 0;
  const int reps = r.uncertainty.replicates;
  lines.push_back("  standard errors and correlations; 'std error': each target's tolerance taken as its "
                  "measurement's standard deviation");
  if (scatter)
    lines.push_back("  'scaled': the same scaled by the residuals' scatter at the solution, " +
                    format_significant(std::sqrt(r.uncertainty.residual_variance), 3) + " tolerance(s) rms over " +
                    std::to_string(r.uncertainty.degrees_of_freedom) + " degree(s) of freedom (independent targets assumed)");
  if (reps >= 2)
    lines.push_back("  'one packing': how far one packing alone moves the estimate, from the " + std::to_string(reps) +
                    " replicates there (the mean of " + std::to_string(reps) + " has 1/sqrt(" + std::to_string(reps) +
                    ") of it; a target computed on one packing carries all of it)");
  const auto report = parameter_report(study, r);
  const Eigen::MatrixXd corr = correlation(r.uncertainty.unit_covariance);
  std::ostringstream header;
  header << "  " << std::left << std::setw(24) << "parameter" << std::setw(14) << "value" << std::setw(14)
         << "std error";
  if (scatter) header << std::setw(14) << "scaled";
  if (reps >= 2) header << std::setw(14) << "one packing";
  for (const auto& p : report) header << std::setw(10) << p.name.substr(0, 9);
  lines.push_back(header.str());
  for (std::size_t i = 0; i < report.size(); ++i) {
    std::ostringstream row;
    row << "  " << std::left << std::setw(24) << report[i].name << std::setw(14) << format_significant(report[i].value, 6)
        << std::setw(14) << format_significant(*report[i].standard_error, 3);
    if (scatter) row << std::setw(14) << format_significant(*report[i].scatter_standard_error, 3);
    if (reps >= 2) row << std::setw(14) << format_significant(*report[i].packing_standard_error, 3);
    for (std::size_t j = 0; j < report.size(); ++j)
      row << std::setw(10) << format_significant(corr(Eigen::Index(i), Eigen::Index(j)), 3);
    lines.push_back(row.str());
  }
  return lines;
}

}  // namespace

CampaignReport run_optimizer_campaign(const Study& study, const CampaignOptions& opt) {
  std::vector<OptimizerSearch> searches;
  for (const ModelCombination& combo : study.combinations) searches.push_back({&study, combo});
  return run_optimizer_searches(searches, opt);
}

CampaignReport run_optimizer_searches(const std::vector<OptimizerSearch>& searches, const CampaignOptions& opt) {
  if (searches.empty()) throw std::logic_error("run_optimizer_searches: no search");
  db::Store store = db::Store::open(opt.db_path, db::OpenMode::create_or_open);
  check_resume_build(store, opt.build, opt.allow_version_change, opt.log);
  std::map<const Study*, std::int64_t> study_ids;  // and each study's finished trials, for max_trials
  std::map<const Study*, std::int64_t> finished, running;
  for (const OptimizerSearch& s : searches) {
    if (study_ids.count(s.study)) continue;
    enqueue_plan(store, *s.study, Plan{});  // refuses a store of another study, records this one
    study_ids[s.study] = store.ensure_study(s.study->name, s.study->json, s.study->hash);
    finished[s.study] = store.finished_trials(study_ids[s.study]);
    running[s.study] = 0;
  }
  const std::int64_t reset = store.reset_running_trials();

  const Study& first = *searches.front().study;
  const OptimizerSpec& spec = *first.optimizer;
  const int dims = int(first.range_parameters().size());
  const int cores = campaign_cores(opt.cores);
  // A search asks for one batch at a time: its replicates (and, for gradients, its difference
  // points). With fewer trials in a batch than jobs, the searches of several combinations run at
  // once, so that every job has a trial; no more workers than that, the rest would only take cores
  // from OpenMP.
  const int batch = first.replicates * (uses_gradient(spec.method) ? 2 * dims + 1 : 1);
  int jobs = opt.jobs > 0 ? opt.jobs : first.jobs > 0 ? first.jobs : cores;
  jobs = std::clamp(std::min(jobs, batch * int(searches.size())), 1, cores);
  const int threads = std::max(1, cores / jobs);
  // Remote workers run as many trials at once as they are, each on the threads it gets here.
  const int slots = opt.workers ? opt.workers->count() : jobs;
  const std::size_t at_once = std::size_t(std::max(1, (slots + batch - 1) / batch));
  const std::size_t per_request = std::size_t(batch);  // trials a search asks for at a time

  const db::TrialCounts counts = store.trial_counts();
  std::int64_t bound = 0;
  for (const OptimizerSearch& s : searches) bound += std::int64_t(s.study->optimizer->max_evaluations) * s.study->replicates;
  std::int64_t own = 0;  // these searches' stored trials (a store of stages holds others too)
  for (const auto& [study, n] : finished) own += n;
  std::ostream* log = opt.log;
  if (log) {
    *log << "demcal run: " << (study_ids.size() == 1 ? first.name : first.name + " and " + std::to_string(study_ids.size() - 1) + " more")
         << ": " << spec.method << " over " << dims << " parameter(s), " << searches.size()
         << " combination(s), at most " << spec.max_evaluations << " evaluation(s) x " << first.replicates
         << " replicate(s) each; " << own << " trial(s) already stored (replayed, not run again); "
         << (opt.workers ? opt.workers->describe() : std::to_string(jobs) + " job(s)") << " x " << threads << " thread(s)";
    if (at_once > 1) *log << ", " << std::min(at_once, searches.size()) << " combinations searched at once";
    *log << "; results in " << store.path() << '\n';
    if (reset > 0) *log << "demcal run: " << reset << " trial(s) left running by an earlier run will run again\n";
  }

  std::vector<std::unique_ptr<BudgetClock>> budgets;
  for (const OptimizerSearch& s : searches) budgets.push_back(std::make_unique<BudgetClock>(*s.study));
  std::vector<std::unique_ptr<SearchState>> state;
  for (const OptimizerSearch& s : searches) {
    auto st = std::make_unique<SearchState>();
    st->tests_hash = tests_hash(*s.study);
    if (s.study->common_random_numbers) st->seed_key = common_seed_key(st->tests_hash, s.combo);
    state.push_back(std::move(st));
  }
  const std::string worker = worker_name();
  WorkQueue<EvaluationRequest> requests;
  std::map<std::int64_t, std::size_t> trial_request;  // trial id -> key in `open`
  std::map<std::size_t, OpenRequest> open;
  std::size_t next_key = 0, started = 0, active = 0;
  std::string stop_reason;  // the first reason to stop: no new search starts after it
  bool interrupted = false;
  CampaignReport report;
  std::vector<std::string> summary;

  auto answer_from_store = [&](OpenRequest& o) {
    const Study& study = *searches[o.request.search].study;
    std::vector<Evaluation> out;
    for (std::int64_t id : o.point_ids) out.push_back(stored_evaluation(store, study, id));
    o.request.answer.set_value(std::move(out));
  };
  // A batch: its points into the store, answered at once when all its trials are stored, else its
  // trials handed to the workers (the whole batch or nothing: an optimiser cannot use half a gradient).
  auto take = [&](EvaluationRequest r, TrialPool& pool) {
    const OptimizerSearch& s = searches[r.search];
    SearchState& st = *state[r.search];
    const auto ranges = s.study->range_parameters();
    Plan plan;
    for (const Eigen::VectorXd& u : r.units) {
      Eigen::VectorXd values(u.size());
      for (Eigen::Index k = 0; k < u.size(); ++k) values[k] = ranges[std::size_t(k)]->range.to_value(u[k]);
      plan.points.push_back(plan_point(*s.study, s.combo, values, st.tests_hash));
      for (PlannedTrial& t : plan_trials(*s.study, plan.points.back(), plan.points.size() - 1, st.seed_key))
        plan.trials.push_back(std::move(t));
    }
    OpenRequest o;
    o.point_ids.resize(plan.points.size());
    for (const auto& [id, index] : enqueue_plan(store, *s.study, plan)) o.point_ids[index] = id;
    std::vector<TrialTask> to_run;
    for (std::size_t i = 0; i < o.point_ids.size(); ++i)
      for (const db::TrialDetail& d : store.show_point(o.point_ids[i]).trials)
        if (d.trial.status == db::TrialStatus::pending || d.trial.status == db::TrialStatus::running)
          to_run.push_back({d.trial, plan.points[i], s.study});
    o.request = std::move(r);
    if (to_run.empty()) return answer_from_store(o);
    std::string why;
    if (opt.stop && opt.stop->load()) {
      interrupted = true;
      why = "interrupted";
    } else if (const std::string b = budgets[o.request.search]->exhausted(finished[s.study] + running[s.study] +
                                                                           std::int64_t(to_run.size()) - 1);
               !b.empty()) {
      why = "budget reached (" + b + ")";
    }
    if (!why.empty()) {
      st.stop_reason = why;
      if (stop_reason.empty()) stop_reason = why;
      return o.request.answer.set_value(std::nullopt);
    }
    const std::size_t key = next_key++;
    o.trials_out = to_run.size();
    running[s.study] += std::int64_t(to_run.size());
    // The batch's claims in one commit; its trials go out once they are in the store.
    store.transaction([&] {
      for (TrialTask& t : to_run) t.trial = store.claim_trial(t.trial.id, worker, 24 * 3600.0, db::unix_now());
    });
    for (TrialTask& t : to_run) {
      trial_request[t.trial.id] = key;
      pool.tasks.push(std::move(t));
    }
    open.emplace(key, std::move(o));
  };
  auto start_search = [&](std::size_t i) {
    SearchState& st = *state[i];
    const OptimizerSearch& s = searches[i];
    st.thread = std::thread([&, i] {
      SearchState& me = *state[i];
      try {
        QueuedEvaluator evaluator(i, requests, me.stop_reason);
        const OptimizerSpec& sp = *s.study->optimizer;
        me.result = sp.method == "ceres"
                        ? least_squares_ceres(sp, dims, int(s.study->targets.size()), evaluator)
                        : minimise_nlopt(sp, dims, evaluator,
                                         std::uint64_t(seed_from_hash(content_hash(
                                             {{"study", s.study->hash}, {"models", s.combo.to_json()}}))));
      } catch (...) {
        me.error = std::current_exception();
      }
      me.done = true;
      requests.push({});  // wakes the writer (an empty batch asks for nothing)
    });
    ++active;
  };
  std::exception_ptr failure;
  {
    // The progress lines count the whole store's trials (a stage's searches come after the earlier
    // stages' trials): the bound is theirs plus what these searches may run.
    const std::int64_t stored = counts.complete + counts.failed + counts.unstable;
    CampaignProgress progress(log, opt.progress_bar, stored - own + bound, counts, std::max<std::int64_t>(0, bound - own),
                              true);
    std::map<const Study*, BestPointWatch> best;  // per study: the progress line shows its search's best
    const std::unique_ptr<TrialPool> pool_owner =
        opt.workers ? opt.workers->start(first, threads) : std::make_unique<WorkerPool>(first, jobs, threads);
    TrialPool& pool = *pool_owner;
    try {
      std::vector<bool> joined(searches.size(), false);
      while (true) {
        while (active < at_once && started < searches.size() && stop_reason.empty()) start_search(started++);
        if (active == 0) break;
        if (auto r = requests.pop_for(std::chrono::milliseconds(open.empty() ? 200 : 0)); r && !r->units.empty())
          take(std::move(*r), pool);
        const std::vector<TrialDone> batch = take_finished(pool.done, std::chrono::milliseconds(open.empty() ? 0 : 20));
        auto search_of = [&](const TrialDone& d) -> const OptimizerSearch& {
          return searches[open.at(trial_request.at(d.task.trial.id)).request.search];
        };
        if (!batch.empty())
          store.transaction([&] {
            for (const TrialDone& d : batch) write_outcome(store, *search_of(d).study, d.task.point, d.task.trial, d.outcome, opt.build);
          });
        for (const TrialDone& d : batch) {
          const OptimizerSearch& s = search_of(d);
          ++finished[s.study];
          --running[s.study];
          ++report.ran;
          progress.trial_done(d.task.trial, d.outcome, best[s.study].after_trial(store, s.study->hash, d.task.trial.point_id),
                              int(std::min(std::size_t(slots), active * per_request)));
          const std::size_t key = trial_request.at(d.task.trial.id);
          trial_request.erase(d.task.trial.id);
          OpenRequest& o = open.at(key);
          if (--o.trials_out == 0) {
            answer_from_store(o);
            open.erase(key);
          }
        }
        for (std::size_t i = 0; i < started; ++i) {
          if (joined[i] || !state[i]->done) continue;
          state[i]->thread.join();
          joined[i] = true;
          --active;
          if (state[i]->error) std::rethrow_exception(state[i]->error);
          const OptimizerSearch& s = searches[i];
          store.write_optimizer_run(study_ids.at(s.study), run_record(*s.study, s.combo, *state[i]->result));
        }
      }
    } catch (...) {
      failure = std::current_exception();
    }
    if (failure) {
      // Every search still waiting gets "stop" so that its thread ends and can be joined.
      stop_reason = stop_reason.empty() ? "stopped on an error" : stop_reason;
      for (auto& [key, o] : open) o.request.answer.set_value(std::nullopt);
      open.clear();
      for (std::size_t i = 0; i < started; ++i) {
        while (!state[i]->done)
          if (auto r = requests.pop_for(std::chrono::milliseconds(50)); r && !r->units.empty())
            r->answer.set_value(std::nullopt);
        if (state[i]->thread.joinable()) state[i]->thread.join();
      }
    }
    progress.finish();
  }
  if (failure) std::rethrow_exception(failure);
  // The summary in the searches' order, whichever finished first.
  for (std::size_t i = 0; i < started; ++i)
    for (const std::string& line : summary_lines(*searches[i].study, searches[i].combo, *state[i]->result))
      summary.push_back(line);
  if (interrupted) {
    report.end = CampaignEnd::interrupted;
    report.message = "interrupted; run the same command again to resume (stored evaluations are replayed)";
  } else if (!stop_reason.empty()) {
    report.end = CampaignEnd::budget;
    report.message = stop_reason + "; raise the budget and run again to resume";
  }
  if (log)
    for (const std::string& line : summary) *log << line << '\n';
  report.counts = store.trial_counts();
  if (report.end == CampaignEnd::finished)
    report.message = "finished: " + std::to_string(report.counts.complete) + " complete, " +
                     std::to_string(report.counts.failed) + " failed, " + std::to_string(report.counts.unstable) +
                     " unstable trial(s), " + std::to_string(report.ran) + " run now, in " +
                     clock_text(budgets.front()->elapsed());
  return report;
}

}  // namespace demcal::calibration
