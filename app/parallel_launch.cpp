#include "app/parallel_launch.hpp"

#include <cstdlib>

namespace demcal::app {

namespace {

// The variable's value as a count (>= 0); -1 when unset or not a number.
int count_of(const char* name) {
  const char* v = std::getenv(name);
  if (!v || !*v) return -1;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  return *end == '\0' && n >= 0 && n < (1L << 30) ? int(n) : -1;
}

}  // namespace

ParallelLaunch parallel_launch() {
  ParallelLaunch p;
  for (const auto& [size, rank] : {std::pair{"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK"}, std::pair{"PMI_SIZE", "PMI_RANK"}})
    if (const int n = count_of(size); n >= 0) {
      p.launched = true;
      p.size = n;
      p.rank = count_of(rank);
      p.by = std::string(size) + "=" + std::to_string(n);
      return p;
    }
  if (const int r = count_of("PMIX_RANK"); r >= 0) {
    p.launched = true;
    p.rank = r;
    p.by = "PMIX_RANK=" + std::to_string(r);
  } else if (const int n = count_of("SLURM_STEP_NUM_TASKS"); n > 1) {
    // Only srun sets the step's task count; a batch script's own shell has SLURM_NTASKS alone.
    p.launched = true;
    p.srun_without_mpi = true;
    p.size = n;
    p.rank = count_of("SLURM_PROCID");
    p.by = "SLURM_STEP_NUM_TASKS=" + std::to_string(n);
  }
  return p;
}

std::string refuse_srun_without_mpi(const ParallelLaunch& launch) {
  if (!launch.srun_without_mpi) return {};
  return "started as one of " + std::to_string(launch.size) + " tasks of srun (" + launch.by +
         ") without an MPI plugin (no PMI_RANK or PMIX_RANK): each task would run the whole campaign into the "
         "same store. Start it with `srun --mpi=pmix` (or pmi2; `srun --mpi=list` shows the site's), or with mpirun "
         "(docs/cluster.md)";
}

std::string refuse_without_mpi(const ParallelLaunch& launch) {
  if (!launch.launched || launch.size == 1 || (launch.size == 0 && launch.rank <= 0)) return {};
  return "started as " +
         (launch.size > 1 ? "one of " + std::to_string(launch.size) + " processes" : "process " + std::to_string(launch.rank)) +
         " of a parallel launcher (" + launch.by +
         "), but this demcal was built without MPI: each process would run the whole campaign into the same "
         "store. Build it with MPI (docs/cluster.md), or run `demcal run` without mpirun or srun";
}

}  // namespace demcal::app
