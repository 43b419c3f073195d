#include "calibration/campaign/screen_campaign.hpp"

#include <map>
#include <ostream>

#include "calibration/campaign/plan_runner.hpp"
#include "db/store.hpp"

namespace demcal::calibration {

std::vector<std::int64_t> promoted_point_ids(const std::vector<db::RankingRow>& ranking, const FidelitySpec& spec) {
  std::vector<std::int64_t> out;
  for (const db::RankingRow& r : ranking) {
    if (r.fidelity_level != spec.screen_level) continue;
    if (spec.promote_best && int(out.size()) >= *spec.promote_best) break;
    if (spec.promote_passing && !(r.criteria_total > 0 && r.criteria_passed == r.criteria_total)) continue;
    out.push_back(r.point_id);
  }
  return out;
}

CampaignReport run_screen_campaign(const Study& study, const CampaignOptions& opt) {
  const FidelitySpec& spec = *study.fidelity;
  const std::vector<PlannedPoint> base = design_points(study);
  Plan screen;
  for (const PlannedPoint& p : base) screen.points.push_back(at_level(study, p, spec.screen_level));
  add_trials(study, screen);
  const std::string coarse = "screen at level " + std::to_string(spec.screen_level) + " (" +
                             spec.levels[std::size_t(spec.screen_level)].name + "): ";
  // Level-0 points exist only once every screen trial had finished. A restart that finds them
  // skips the screen phase: its pending trials (left by a kill) belong to level 0, not to it.
  bool promoted_before = false;
  {
    db::Store store = db::Store::open(opt.db_path, db::OpenMode::create_or_open);
    // This study's points only: a store of a study of stages holds the other stages' too.
    db::Statement q = store.connection().prepare(
        "SELECT count(*) FROM points AS p JOIN study AS s ON s.id = p.study_id WHERE p.fidelity_level = 0 AND s.hash = ?");
    q.bind_text(1, study.hash);
    promoted_before = q.step() && q.column_int64(0) > 0;
  }
  CampaignReport first;
  if (!promoted_before) {
    first = run_plan(study, screen, opt, coarse);
    if (first.end != CampaignEnd::finished || first.counts.pending + first.counts.running > 0) return first;
  }

  // Every screen trial has finished, so the ranking of the screen points is final and the same on
  // every restart: the promoted points, their hashes and trials are too.
  std::vector<std::int64_t> ids;
  std::map<std::int64_t, std::size_t> index;  // screen point id -> index into base
  {
    const db::Store store = db::Store::open(opt.db_path, db::OpenMode::read_only);
    ids = promoted_point_ids(store.study_ranking(study.hash, -1), spec);
    for (std::size_t i = 0; i < base.size(); ++i) {
      db::Statement q = store.connection().prepare("SELECT id FROM points WHERE hash = ?");
      q.bind_text(1, screen.points[i].hash);
      if (q.step()) index[q.column_int64(0)] = i;
    }
  }
  Plan fine;
  for (std::int64_t id : ids)
    if (const auto it = index.find(id); it != index.end()) fine.points.push_back(at_level(study, base[it->second], 0));
  if (opt.log)
    *opt.log << "demcal run: " << fine.points.size() << " of " << base.size() << " screened point(s) promoted to level 0 ("
             << spec.levels[0].name << ")\n";
  if (fine.points.empty()) return first;
  add_trials(study, fine);
  CampaignReport second = run_plan(study, fine, opt, "level 0 (" + spec.levels[0].name + "): ");
  second.ran += first.ran;
  return second;
}

}  // namespace demcal::calibration
