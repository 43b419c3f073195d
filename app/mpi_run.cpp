#include "app/mpi_run.hpp"

#include <mpi.h>
#include <unistd.h>

#include <iostream>

#include "calibration/campaign/mpi_pool.hpp"
#include "kernel/common/input_error.hpp"

namespace demcal::app {

namespace {

// The program's own file, which every worker rank starts once per trial.
std::string self_exe() {
  char path[4096];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  return n > 0 ? std::string(path, std::size_t(n)) : std::string("/proc/self/exe");
}

}  // namespace

std::string mpi_library() {
  char text[MPI_MAX_LIBRARY_VERSION_STRING];
  int n = 0;
  MPI_Get_library_version(text, &n);
  std::string s(text, std::size_t(n));
  if (const auto end = s.find_first_of(",\n"); end != std::string::npos) s.resize(end);
  return s;
}

int run_mpi(const Args& args) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  struct Finalize {
    ~Finalize() { MPI_Finalize(); }
  } finalize;
  // The pool talks to the workers from its own thread while the writer's thread waits on it.
  if (provided < MPI_THREAD_SERIALIZED)
    throw InputError("the MPI library offers thread level " + std::to_string(provided) +
                     "; demcal needs MPI_THREAD_SERIALIZED (" + std::to_string(MPI_THREAD_SERIALIZED) + ")");
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size == 1) {
    std::cerr << "demcal run: one MPI process: the trials run on its own threads\n";
    return run_study(args, nullptr);
  }
  if (rank != 0) {
    calibration::serve_trials(self_exe());
    return 0;
  }
  calibration::MpiWorkers workers(size, &std::cerr);
  // Also when the campaign throws (a bad study): the workers must not wait for trials forever.
  struct Release {
    calibration::MpiWorkers& w;
    ~Release() { w.release(); }
  } release{workers};
  return run_study(args, &workers);
}

}  // namespace demcal::app
