#pragma once
// Which results a store of a study of stages may hold, as the study is edited between runs. A store
// keeps what an earlier version of the study ran where this version has it unchanged: a stage of the
// same name at the same place whose study (its tests, models, parameters, targets and, for a stage
// with "from", the values it took) hashes the same. So adding a stage, or editing one that has not
// run yet, goes on in the same store, and the stages before it are not run again; a stage that ran
// and was edited since needs a new store, or its old and new points would be ranked together.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "calibration/study/stages.hpp"
#include "db/trial_costs.hpp"

namespace demcal::calibration {

// What in `stored` this study of stages cannot share a store with, for a message ("the results of
// ..."); nullopt when nothing. Checks what is known before any stage runs: every stored study is a
// stage of a study of stages of this name, and one of an earlier version is at a place that this
// version has a stage of that name, without "from" the same study.
std::optional<std::string> stages_store_conflict(const std::vector<db::StoredStudy>& stored, const StagedStudy& staged);

// The same for stage k once its studies are known (`hashes`: one per combination for a stage with
// "from"): an earlier version's study of the stage must be one of them. Throws InputError naming the
// store at `path` and the stage.
void check_earlier_stage_studies(const std::string& path, const std::vector<db::StoredStudy>& stored,
                                 const StagedStudy& staged, std::size_t k, const std::vector<std::string>& hashes);

}  // namespace demcal::calibration
