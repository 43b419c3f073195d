#pragma once
// Whether a parallel launcher (mpirun, srun) started this process as one of several, read from the
// variables launchers set before MPI starts: OMPI_COMM_WORLD_SIZE and OMPI_COMM_WORLD_RANK (Open
// MPI's mpirun), PMI_SIZE and PMI_RANK (MPICH, srun --mpi=pmi2), PMIX_RANK (PMIx: Open MPI 4's
// mpirun, srun --mpi=pmix; it gives no size). srun without an MPI plugin (--mpi=none, or a site
// whose default is none) sets none of them, only SLURM_STEP_NUM_TASKS and SLURM_PROCID.
#include <string>

namespace demcal::app {

struct ParallelLaunch {
  bool launched = false;
  int size = 0;    // processes started together; 0: not known
  int rank = -1;   // this one's; -1: not known
  std::string by;  // the variable that said so, "OMPI_COMM_WORLD_SIZE=3", for messages
  bool srun_without_mpi = false;  // several srun tasks that MPI cannot join into one job
};

ParallelLaunch parallel_launch();

// The message `demcal run` refuses with when it was built without MPI and started as one of
// several processes (each would run the whole campaign into the same store); empty otherwise.
std::string refuse_without_mpi(const ParallelLaunch& launch);

// The message `demcal run` refuses with, with or without MPI, when srun started several tasks
// without an MPI plugin: each would start as a job of one process and run the whole campaign into
// the same store. Empty otherwise.
std::string refuse_srun_without_mpi(const ParallelLaunch& launch);

}  // namespace demcal::app
