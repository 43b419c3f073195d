// How demcal tells that a parallel launcher started it, from the variables launchers set, and the
// refusals that follow. The end-to-end refusal of a build without MPI can only run in such a build
// (MpiRun.WithoutMpiARunStartedAsSeveralProcessesIsRefused); the decision and its message are
// checked here in every build.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "app/parallel_launch.hpp"

namespace demcal::app {
namespace {

// Sets the launcher variables of one test and clears the others; restores nothing of the
// environment the test runner had, since none of them is set there.
class LaunchEnvironment : public ::testing::Test {
 protected:
  void SetUp() override { clear(); }
  void TearDown() override { clear(); }
  static void clear() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK", "PMI_SIZE", "PMI_RANK", "PMIX_RANK",
                          "SLURM_STEP_NUM_TASKS", "SLURM_PROCID"})
      unsetenv(v);
  }
};

TEST_F(LaunchEnvironment, NoLauncherIsNoLaunchAndNothingIsRefused) {
  const ParallelLaunch p = parallel_launch();
  EXPECT_FALSE(p.launched);
  EXPECT_EQ(refuse_without_mpi(p), "");
  EXPECT_EQ(refuse_srun_without_mpi(p), "");
}

TEST_F(LaunchEnvironment, SeveralProcessesOfMpirunAreRefusedWithoutMpi) {
  setenv("OMPI_COMM_WORLD_SIZE", "3", 1);
  setenv("OMPI_COMM_WORLD_RANK", "1", 1);
  const ParallelLaunch p = parallel_launch();
  EXPECT_TRUE(p.launched);
  EXPECT_EQ(p.size, 3);
  EXPECT_EQ(p.rank, 1);
  EXPECT_EQ(refuse_without_mpi(p),
            "started as one of 3 processes of a parallel launcher (OMPI_COMM_WORLD_SIZE=3), but this demcal was built "
            "without MPI: each process would run the whole campaign into the same store. Build it with MPI "
            "(docs/cluster.md), or run `demcal run` without mpirun or srun");
  EXPECT_EQ(refuse_srun_without_mpi(p), "");  // MPI can join these: only a build without it refuses
}

TEST_F(LaunchEnvironment, OneProcessOfALauncherRunsAsOnAWorkstation) {
  setenv("OMPI_COMM_WORLD_SIZE", "1", 1);
  EXPECT_EQ(refuse_without_mpi(parallel_launch()), "");
  clear();
  setenv("PMIX_RANK", "0", 1);  // PMIx gives no size: rank 0 runs, the others refuse
  EXPECT_EQ(refuse_without_mpi(parallel_launch()), "");
  setenv("PMIX_RANK", "2", 1);
  EXPECT_NE(refuse_without_mpi(parallel_launch()).find("started as process 2 of a parallel launcher (PMIX_RANK=2)"),
            std::string::npos);
}

TEST_F(LaunchEnvironment, SrunTasksWithoutAnMpiPluginAreRefusedInEitherBuild) {
  setenv("SLURM_STEP_NUM_TASKS", "4", 1);
  setenv("SLURM_PROCID", "2", 1);
  const ParallelLaunch p = parallel_launch();
  EXPECT_TRUE(p.srun_without_mpi);
  EXPECT_EQ(p.rank, 2);
  EXPECT_NE(refuse_srun_without_mpi(p).find("started as one of 4 tasks of srun (SLURM_STEP_NUM_TASKS=4) without an MPI plugin"),
            std::string::npos);
  // With a PMI plugin the same step is an MPI job of 4 ranks, not a plain srun.
  setenv("PMI_SIZE", "4", 1);
  setenv("PMI_RANK", "2", 1);
  EXPECT_FALSE(parallel_launch().srun_without_mpi);
  clear();
  // One task (srun -n 1, or a batch script's shell, which has SLURM_NTASKS but no step count).
  setenv("SLURM_STEP_NUM_TASKS", "1", 1);
  EXPECT_FALSE(parallel_launch().launched);
}

}  // namespace
}  // namespace demcal::app
