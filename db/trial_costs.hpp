#pragma once
// What the finished trials of a store cost, for planning a campaign before it is submitted
// (`demcal validate STUDY.json --workers W --threads T --db STORE`): per trial its study, stage and
// fidelity level (the cost depends on the tests and the level), its status and its measured cost.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "db/records.hpp"
#include "db/store.hpp"

namespace demcal::db {

struct TrialCost {
  std::string study_name;
  std::string study_hash;
  std::string stage;  // the stage of a study of stages its study is; empty for a study on its own
  std::string normal, tangential, adhesion, rolling;
  int fidelity_level = 0;
  TrialStatus status = TrialStatus::complete;  // complete, failed or unstable
  double wall_seconds = 0;                     // [s]
  std::optional<double> cpu_seconds;           // [s] all its threads; NULL when trials ran side by side
  std::int64_t particles = 0;                  // summed over the tests
  std::int64_t steps = 0;                      // summed over the tests
  std::optional<std::int64_t> particle_steps;  // particles x steps of each test, summed
};

// An optimiser search that has ended (converged, at max_evaluations, or failed: an optimizer_runs row
// not `stopped`): a rerun replays it from the store and runs nothing more of it.
struct EndedSearch {
  std::string stage;  // as in TrialCost
  std::string normal, tangential, adhesion, rolling;
};

struct StoredCosts {
  std::vector<TrialCost> trials;  // every finished trial (complete, failed, unstable), by trial id
  std::vector<EndedSearch> ended_searches;
};

// From one snapshot.
StoredCosts stored_costs(const Store& store);

// Name and hash of every study the store holds, by id, and the stage it is of a study of stages.
struct StoredStudy {
  std::string name, hash;
  std::string staged_hash;  // of the study of stages it is a stage of; empty for none
  std::string staged_name;  // that study of stages' name; empty for none
  std::string stage;        // the stage's name; empty for none
  int position = -1;        // the stage's place in the list, 0-based; -1 for none
};
std::vector<StoredStudy> stored_studies(const Store& store);

}  // namespace demcal::db
