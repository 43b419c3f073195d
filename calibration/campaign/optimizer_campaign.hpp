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

}  // namespace demcal::calibration
