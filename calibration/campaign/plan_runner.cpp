#include "calibration/campaign/plan_runner.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <ostream>
#include <vector>

#include "calibration/campaign/build_check.hpp"
#include "calibration/campaign/campaign_budget.hpp"
#include "calibration/campaign/campaign_progress.hpp"
#include "calibration/campaign/campaign_store.hpp"
#include "calibration/campaign/worker_pool.hpp"
#include "kernel/common/input_error.hpp"

namespace demcal::calibration {

CampaignReport run_plan(const Study& study, const Plan& plan, const CampaignOptions& opt, const std::string& phase) {
  return run_plans({{&study, &plan}}, opt, phase);
}

CampaignReport run_plans(const std::vector<StudyPlan>& plans, const CampaignOptions& opt, const std::string& phase) {
  const Study& study = *plans.front().study;
  db::Store store = db::Store::open(opt.db_path, db::OpenMode::create_or_open);
  check_resume_build(store, opt.build, opt.allow_version_change, opt.log);
  // Each point's study and planned point.
  std::map<std::int64_t, std::pair<const Study*, const PlannedPoint*>> point_index;
  std::size_t points = 0;
  for (const StudyPlan& p : plans) {
    for (const auto& [id, k] : enqueue_plan(store, *p.study, *p.plan)) point_index[id] = {p.study, &p.plan->points[k]};
    points += p.plan->points.size();
  }
  const std::int64_t reset = store.reset_running_trials();

  const int cores = campaign_cores(opt.cores);
  db::TrialCounts counts = store.trial_counts();
  const std::int64_t to_run = counts.pending;
  int jobs = opt.jobs > 0 ? opt.jobs : study.jobs > 0 ? study.jobs : cores;
  jobs = int(std::clamp<std::int64_t>(std::min<std::int64_t>(jobs, to_run), 1, cores));
  const int threads = std::max(1, cores / jobs);
  const int slots = opt.workers ? opt.workers->count() : jobs;  // trials at once
  std::ostream* log = opt.log;
  if (log) {
    *log << "demcal run: " << study.name << ": " << phase;
    if (plans.size() > 1) *log << plans.size() << " combinations side by side, ";
    *log << points << " points, " << counts.total() << " trials, "
         << counts.complete + counts.failed + counts.unstable << " already finished, " << to_run << " to run; "
         << (opt.workers ? opt.workers->describe() : std::to_string(jobs) + " job(s)") << " x " << threads
         << " thread(s); results in " << store.path() << '\n';
    if (reset > 0) *log << "demcal run: " << reset << " trial(s) left running by an earlier run will run again\n";
  }

  const BudgetClock budget(study);
  CampaignReport report;
  std::string budget_reason;
  std::int64_t finished = counts.complete + counts.failed + counts.unstable;
  const std::string worker = worker_name();
  {
    CampaignProgress progress(log, opt.progress_bar, counts.total(), counts, to_run);
    std::map<const Study*, BestPointWatch> best;  // per study: a line shows the best of its trial's study
    const std::unique_ptr<TrialPool> pool =
        opt.workers ? opt.workers->start(study, threads) : std::make_unique<WorkerPool>(study, jobs, threads);
    // Claimed trials, running or waiting for a worker. With trials of under a second, one more
    // waits per slot, so a worker that finishes finds its next trial at once while the writer
    // commits, and finished trials pile up into batches of one commit. Longer trials gain nothing
    // from it, and only as many are claimed as run, so that a stop (Ctrl-C) starts nothing new.
    int in_flight = 0;
    double wall_stored = 0;  // seconds of the trials this run stored
    constexpr double kShortTrial = 1.0;  // [s] mean wall time under which the writer's commit is felt
    const auto depth = [&] { return report.ran > 0 && wall_stored < kShortTrial * double(report.ran) ? 2 * slots : slots; };
    bool exhausted = false;
    for (;;) {
      const bool stopping = opt.stop && opt.stop->load();
      // The claims in one commit; the tasks go out once it is in the store.
      std::vector<TrialTask> claimed;
      if (!stopping && !exhausted && budget_reason.empty() && in_flight < depth()) store.transaction([&] {
        while (!stopping && !exhausted && budget_reason.empty() && in_flight + int(claimed.size()) < depth()) {
          budget_reason = budget.exhausted(finished + in_flight + std::int64_t(claimed.size()));
          if (!budget_reason.empty()) break;
          // The lease only matters to a second runner on the same file; on restart, running
          // trials are reset anyway.
          auto trial = store.claim_next_trial(worker, 24 * 3600.0, db::unix_now());
          if (!trial) {
            exhausted = true;
            break;
          }
          const auto idx = point_index.find(trial->point_id);
          if (idx == point_index.end())
            throw InputError(store.path() + ": trial " + std::to_string(trial->id) + " belongs to no point of this study");
          claimed.push_back({*trial, *idx->second.second, idx->second.first});
        }
      });
      for (TrialTask& t : claimed) pool->tasks.push(std::move(t));
      in_flight += int(claimed.size());
      if (in_flight == 0) break;
      std::vector<TrialDone> batch = take_finished(pool->done, std::chrono::milliseconds(200));
      if (batch.empty()) continue;
      store.transaction([&] {
        for (const TrialDone& d : batch) write_outcome(store, *d.task.study, d.task.point, d.task.trial, d.outcome, opt.build);
      });
      for (const TrialDone& d : batch) {
        --in_flight;
        wall_stored += d.outcome.wall_seconds;
        ++finished;
        ++report.ran;
        const Study& of = *d.task.study;
        progress.trial_done(d.task.trial, d.outcome, best[&of].after_trial(store, of.hash, d.task.trial.point_id), slots);
      }
    }
  }
  report.counts = store.trial_counts();
  const std::int64_t left = report.counts.pending + report.counts.running;
  if (opt.stop && opt.stop->load()) {
    report.end = CampaignEnd::interrupted;
    report.message = "interrupted; " + std::to_string(left) + " trial(s) not run; run the same command again to resume";
  } else if (!budget_reason.empty() && left > 0) {
    report.end = CampaignEnd::budget;
    report.message = "budget reached (" + budget_reason + "); " + std::to_string(left) +
                     " trial(s) not run; raise the budget and run again to resume";
  } else {
    report.end = CampaignEnd::finished;
    report.message = "finished: " + std::to_string(report.counts.complete) + " complete, " +
                     std::to_string(report.counts.failed) + " failed, " + std::to_string(report.counts.unstable) +
                     " unstable, in " + clock_text(budget.elapsed());
  }
  return report;
}

}  // namespace demcal::calibration
