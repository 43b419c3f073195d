#pragma once
// `demcal run` for a study with an "optimizer": per model combination, NLopt or Ceres searches the
// range parameters; every point it asks for is an ordinary design point with its replicate
// trials in the store, so rank, show, export and analyze see an optimizer campaign like a
// design one. Resuming is replaying: the optimiser starts again from the same place with the same
// random seed, every point it asks for that the store already holds (same content hash) is
// answered from the stored trials without running anything, so it retraces its path exactly and
// carries on where the last run stopped. Replicate r has the same packing seed at every point of a
// combination (common random numbers): a noisy response such as a repose angle then changes with
// the parameters rather than with each point's packing, which finite differences and model-based
// optimisers need. One optimizer_runs row per combination keeps the
// optimiser's own view (its history, best point, penalties, and for Ceres the parameters'
// standard errors and correlations).
#include <string>
#include <vector>

#include "calibration/campaign/campaign.hpp"
#include "calibration/optimizers/optimizer.hpp"
#include "calibration/study/study.hpp"

namespace demcal::calibration {

// The least-squares residual of one target (what Ceres minimises the squares of):
//   value target with tolerance > 0:   (mean - value) / tolerance,
//   value target without a tolerance:  (mean - value) / |value| (or / 1 when value is 0),
//   range target:                      0 inside; outside, the distance to the nearer edge over
//                                      half the range's width.
// A tolerance that is the measurement's standard deviation makes the covariance Ceres computes
// from these the parameters' covariance.
double target_residual(const Target& target, double mean);

// Throws InputError for a store holding a different study, db::DbError for a file that is not a
// demcal store.
CampaignReport run_optimizer_campaign(const Study& study, const CampaignOptions& options);

// One optimiser run: a study with an "optimizer" and one of its model combinations.
struct OptimizerSearch {
  const Study* study = nullptr;
  ModelCombination combo;
};

// Runs the searches, several at once when one search's batch (its replicates, or a gradient's
// points) has fewer trials than there are jobs; the calling thread stays the store's only writer
// and each optimiser waits on it for its answers, so a search's path, its points and their seeds
// are those of a search run alone. The searches share the first one's method, replicates and jobs
// (a study, or one stage's studies, one per combination); each keeps its own study's budget
// (max_trials over that study's trials). optimizer_runs rows are written as searches end; the
// summary lines follow the searches' order.
CampaignReport run_optimizer_searches(const std::vector<OptimizerSearch>& searches, const CampaignOptions& options);

}  // namespace demcal::calibration
