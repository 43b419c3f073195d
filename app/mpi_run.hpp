#pragma once
// `mpirun -np N demcal run STUDY.json` (app/mpi_run.cpp, built only with MPI): rank 0 runs the
// campaign with the other ranks as its workers (calibration/campaign/mpi_pool.hpp); one process
// alone runs it on its own threads.
#include "app/commands.hpp"

namespace demcal::app {

int run_mpi(const Args& args);

// "Open MPI v4.1.4, ..." (the library's own words, first line), for `demcal --version`.
std::string mpi_library();

}  // namespace demcal::app
