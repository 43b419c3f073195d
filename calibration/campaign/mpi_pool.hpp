#pragma once
// The trial workers of `mpirun -np N demcal run STUDY.json`: rank 0 runs the campaign exactly as
// on one machine and is the store's only writer; ranks 1..N-1 each run one trial at a time, in a
// process of its own (trial_process.hpp) with the OpenMP threads rank 0 gives it, and send the
// outcome back. A worker needs neither the store nor the study: it gets the trial's patched
// scenes (trial_wire.hpp). A trial whose process dies runs once more, on another rank where one
// is free; when it dies again it is stored failed with both reasons.
//
// Built only with MPI (DEMCAL_WITH_MPI); nothing outside mpi_pool.cpp and app/mpi_run.cpp
// includes mpi.h. MPI must have been initialised with at least MPI_THREAD_SERIALIZED: the
// pool talks to the workers from a thread of its own while the writer thread waits on its queues.
#include <memory>
#include <ostream>
#include <string>

#include "calibration/campaign/trial_pool.hpp"

namespace demcal::calibration {

// Rank 0's side: the ranks 1..size-1 of MPI_COMM_WORLD as the campaign's workers.
class MpiWorkers : public RemoteWorkers {
 public:
  // log: a line per trial whose process died (nullptr: none).
  MpiWorkers(int size, std::ostream* log) : size_(size), log_(log) {}
  int count() const override { return size_ - 1; }
  std::string describe() const override;
  std::unique_ptr<TrialPool> start(const Study& study, int threads) override;
  // Tells every worker rank to leave serve_trials. No pool may be running.
  void release();

 private:
  int size_;
  std::ostream* log_;
};

// What ranks 1..N-1 do: run the trials rank 0 sends until it says stop. exe: the demcal program,
// started once per trial (`demcal trial`).
void serve_trials(const std::string& exe);

}  // namespace demcal::calibration
