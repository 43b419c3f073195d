#pragma once
// The demcal verbs. Each takes the arguments after the verb and returns the process exit code.
// Results a program reads go to stdout (JSON or CSV); what a person reads goes to stderr.
#include <iosfwd>
#include <string>
#include <vector>

#include "db/records.hpp"
#include "db/store.hpp"

namespace demcal::calibration {
class RemoteWorkers;
}

namespace demcal::app {

using Args = std::vector<std::string>;

int simulate(const Args& args);
int models(const Args& args);
int bench(const Args& args);
int validate(const Args& args);
// Under mpirun or srun, with MPI built: run_mpi (app/mpi_run.hpp); without MPI, refused when
// started as one of several processes; else run_study on this process's threads.
int run(const Args& args);
// The campaign of `demcal run ARGS`, its trials on `workers` (nullptr: threads of this process).
int run_study(const Args& args, calibration::RemoteWorkers* workers);
int trial(const Args& args);  // `demcal trial`: one trial process of an MPI worker
int rank(const Args& args);
int show(const Args& args);
int builds(const Args& args);
int export_results(const Args& args);
int analyze(const Args& args);
int report(const Args& args);
int version(const Args& args);  // `demcal --version`

// The ranking as an aligned table for people (run and rank print it).
void print_ranking_table(std::ostream& out, const std::vector<db::RankingRow>& rows);

// The study ids of stage `name` in a store of a study of stages (`--stage NAME` of rank and report);
// an InputError naming `path` and the stages the store has when there is none of that name.
std::vector<std::int64_t> stage_studies(const db::Store& store, const std::string& path, const std::string& name);

}  // namespace demcal::app
