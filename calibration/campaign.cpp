#include "calibration/campaign.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <thread>

#include "calibration/campaign_store.hpp"
#include "calibration/work_queue.hpp"
#include "kernel/common/input_error.hpp"

namespace demcal::calibration {

namespace {

using Clock = std::chrono::steady_clock;

struct Task {
  db::TrialRecord trial;
  std::size_t point = 0;
};

struct Done {
  Task task;
  TrialOutcome outcome;
};

// Workers only run trials; everything they learn goes back through `done`.
class WorkerPool {
 public:
  WorkerPool(const Study& study, const Plan& plan, int jobs, int threads) {
    for (int j = 0; j < jobs; ++j)
      workers_.emplace_back([this, &study, &plan, threads] {
        omp_set_num_threads(threads);
        while (auto task = tasks.pop())
          done.push({*task, run_trial(study, plan.points[task->point], threads, task->trial.seed)});
      });
  }
  // Lets every worker finish the trial it holds, then joins; also on an exception in the writer.
  ~WorkerPool() {
    tasks.close();
    for (auto& w : workers_) w.join();
  }
  WorkQueue<Task> tasks;
  WorkQueue<Done> done;

 private:
  std::vector<std::thread> workers_;
};

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  std::ostringstream o;
  o << s / 3600 << ':' << std::setw(2) << std::setfill('0') << (s / 60) % 60 << ':' << std::setw(2) << s % 60;
  return o.str();
}

std::string number_text(double v, int precision) {
  std::ostringstream o;
  o << std::setprecision(precision) << v;
  return o.str();
}

// Seconds from now until the next local HH:MM.
double seconds_until(int minute_of_day) {
  const std::time_t now = std::time(nullptr);
  std::tm local = *std::localtime(&now);
  const int now_s = local.tm_hour * 3600 + local.tm_min * 60 + local.tm_sec;
  int wait = minute_of_day * 60 - now_s;
  if (wait <= 0) wait += 24 * 3600;
  return wait;
}

std::string worker_name() {
  char host[256] = "host";
  gethostname(host, sizeof host - 1);
  return std::string(host) + ":" + std::to_string(getpid());
}

}  // namespace

CampaignReport run_campaign(const Study& study, const CampaignOptions& opt) {
  if (study.optimizer)
    throw InputError(study.file + ": /optimizer: optimizer studies are validated, but `demcal run` runs design "
                                  "studies only in this version; use a \"design\"");
  const Plan plan = plan_campaign(study);
  db::Store store = db::Store::open(opt.db_path, db::OpenMode::create_or_open);
  const auto point_index = enqueue_plan(store, study, plan);
  const std::int64_t reset = store.reset_running_trials();

  const int cores = opt.cores > 0 ? opt.cores : std::max(1, int(std::thread::hardware_concurrency()));
  db::TrialCounts counts = store.trial_counts();
  const std::int64_t to_run = counts.pending;
  int jobs = opt.jobs > 0 ? opt.jobs : study.jobs > 0 ? study.jobs : cores;
  jobs = int(std::clamp<std::int64_t>(std::min<std::int64_t>(jobs, to_run), 1, cores));
  const int threads = std::max(1, cores / jobs);
  std::ostream* log = opt.log;
  if (log) {
    *log << "demcal run: " << study.name << ": " << plan.points.size() << " points, " << counts.total() << " trials, "
         << counts.complete + counts.failed + counts.unstable << " already finished, " << to_run << " to run; "
         << jobs << " job(s) x " << threads << " thread(s); results in " << store.path() << '\n';
    if (reset > 0) *log << "demcal run: " << reset << " trial(s) left running by an earlier run will run again\n";
  }

  const auto start = Clock::now();
  std::optional<double> deadline;  // seconds after start
  std::string deadline_reason;
  if (study.budget.max_hours) {
    deadline = *study.budget.max_hours * 3600.0;
    deadline_reason = "max_hours " + number_text(*study.budget.max_hours, 6);
  }
  if (study.budget.stop_at_minute) {
    const double until = seconds_until(*study.budget.stop_at_minute);
    if (!deadline || until < *deadline) {
      deadline = until;
      deadline_reason = "stop_at " + study.json["budget"]["stop_at"].get<std::string>();
    }
  }
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };

  CampaignReport report;
  std::string budget_reason;
  std::int64_t finished = counts.complete + counts.failed + counts.unstable;
  const std::string worker = worker_name();
  {
    WorkerPool pool(study, plan, jobs, threads);
    int in_flight = 0;
    bool exhausted = false;
    for (;;) {
      const bool stopping = opt.stop && opt.stop->load();
      while (!stopping && !exhausted && budget_reason.empty() && in_flight < jobs) {
        if (study.budget.max_trials && finished + in_flight >= *study.budget.max_trials) {
          budget_reason = "max_trials " + std::to_string(*study.budget.max_trials);
          break;
        }
        if (deadline && elapsed() >= *deadline) {
          budget_reason = deadline_reason;
          break;
        }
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
        pool.tasks.push({*trial, idx->second});
        ++in_flight;
      }
      if (in_flight == 0) break;
      auto done = pool.done.pop_for(std::chrono::milliseconds(200));
      if (!done) continue;
      --in_flight;
      write_outcome(store, study, plan.points[done->task.point], done->task.trial, done->outcome);
      ++finished;
      ++report.ran;
      if (!log) continue;
      const auto best = store.ranking(1);
      const double rate = elapsed() / double(report.ran);
      const std::int64_t remaining = to_run - report.ran;
      *log << '[' << finished << '/' << counts.total() << "] point " << done->task.trial.point_id << " rep "
           << done->task.trial.replicate << ' ' << db::to_string(done->outcome.status) << ' '
           << number_text(done->outcome.wall_seconds, 2) << " s";
      if (!done->outcome.reason.empty()) *log << " (" << done->outcome.reason << ')';
      if (!best.empty()) {
        *log << "  best: point " << best[0].point_id;
        if (best[0].objective) *log << " objective " << number_text(*best[0].objective, 3);
        if (best[0].criteria_total > 0)
          *log << " passed " << best[0].criteria_passed << '/' << best[0].criteria_total;
      }
      *log << "  ETA " << clock_text(rate * double(std::max<std::int64_t>(0, remaining))) << '\n';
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
                     " unstable, in " + clock_text(elapsed());
  }
  return report;
}

}  // namespace demcal::calibration
