#pragma once
// The trial workers of a campaign on one machine: threads that only run trials, handed to them and
// handed back through the pool's queues, so that the writer thread stays the only one to touch
// the store. Design and optimizer campaigns share it; the MPI pool (mpi_pool.hpp) is the other
// kind of worker behind the same two queues.
#include <omp.h>

#include <thread>
#include <vector>

#include "calibration/campaign/trial_pool.hpp"

namespace demcal::calibration {

class WorkerPool : public TrialPool {
 public:
  WorkerPool(const Study& study, int jobs, int threads) {
    for (int j = 0; j < jobs; ++j)
      workers_.emplace_back([this, &study, jobs, threads] {
        omp_set_num_threads(threads);
        while (auto task = tasks.pop()) {
          TrialOutcome outcome = run_trial(task->study ? *task->study : study, task->point, threads, task->trial.seed);
          // A trial of several threads is timed by the process's CPU clock, which is that trial's only
          // when no other trial runs beside it; a one-thread trial by its own thread's clock.
          if (jobs > 1 && threads > 1) outcome.cpu_seconds.reset();
          done.push({*task, std::move(outcome)});
        }
      });
  }
  // Lets every worker finish the trial it holds, then joins; also on an exception in the writer.
  ~WorkerPool() override {
    tasks.close();
    for (auto& w : workers_) w.join();
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

 private:
  std::vector<std::thread> workers_;
};

}  // namespace demcal::calibration
