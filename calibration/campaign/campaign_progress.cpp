#include "calibration/campaign/campaign_progress.hpp"
#include "kernel/common/format.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace demcal::calibration {

namespace {

}  // namespace

const std::optional<db::RankingRow>& BestPointWatch::after_trial(const db::Store& store, const std::string& study_hash,
                                                                 std::int64_t point_id) {
  if (!best_ || best_->point_id == point_id) {
    const auto top = store.study_ranking(study_hash, 1);
    best_ = top.empty() ? std::nullopt : std::optional<db::RankingRow>(top[0]);
  } else if (store.ranks_before(point_id, best_->point_id)) {
    best_ = store.point_ranking_row(point_id);
  }
  return best_;
}

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  std::ostringstream o;
  o << s / 3600 << ':' << std::setw(2) << std::setfill('0') << (s / 60) % 60 << ':' << std::setw(2) << s % 60;
  return o.str();
}

CampaignProgress::CampaignProgress(std::ostream* log, bool bar, std::int64_t total, const db::TrialCounts& finished,
                                   std::int64_t to_run, bool total_is_bound)
    : log_(log),
      bar_(bar && log),
      total_(total),
      done_(finished.complete),
      failed_(finished.failed + finished.unstable),
      to_run_(to_run),
      bound_(total_is_bound) {
  if (bar_) draw();
}

CampaignProgress::~CampaignProgress() { finish(); }

double CampaignProgress::eta_seconds() const {
  const std::int64_t left = std::max<std::int64_t>(0, to_run_ - ran_);
  if (ran_ == 0 || left == 0) return 0.0;
  const std::int64_t side_by_side = std::clamp<std::int64_t>(at_once_, 1, left);
  return wall_ / double(ran_) * double(left) / double(side_by_side);
}

void CampaignProgress::trial_done(const db::TrialRecord& trial, const TrialOutcome& outcome,
                                  const std::optional<db::RankingRow>& best, int at_once) {
  ++ran_;
  wall_ += outcome.wall_seconds;
  at_once_ = at_once;
  (outcome.status == db::TrialStatus::complete ? done_ : failed_) += 1;
  if (best && best->objective) best_ = best->objective;
  if (!log_) return;
  if (bar_) {
    draw();
    return;
  }
  // One write per line: the log is usually std::cerr, which is unbuffered and would make each piece
  // a system call of its own (24 a line, a third of the writer's time on trials of milliseconds).
  std::ostringstream line;
  line << '[' << done_ + failed_ << '/' << (bound_ ? "<=" : "") << total_ << "] point " << trial.point_id << " rep "
       << trial.replicate << ' ' << db::to_string(outcome.status) << ' ' << format_significant(outcome.wall_seconds, 2)
       << " s";
  if (!outcome.reason.empty()) line << " (" << outcome.reason << ')';
  if (best) {
    line << "  best: point " << best->point_id;
    if (best->objective) line << " objective " << format_significant(*best->objective, 3);
    if (best->criteria_total > 0) line << " passed " << best->criteria_passed << '/' << best->criteria_total;
  }
  line << "  ETA " << clock_text(eta_seconds()) << '\n';
  *log_ << line.str();
}

void CampaignProgress::draw() {
  constexpr int kWidth = 24;
  const double fraction = total_ > 0 ? std::clamp(double(done_ + failed_) / double(total_), 0.0, 1.0) : 0.0;
  const int filled = int(std::lround(fraction * kWidth));
  std::ostringstream line;
  line << '\r' << '[' << std::string(std::size_t(filled), '#') << std::string(std::size_t(kWidth - filled), '.')
       << "] " << done_ << " done, " << failed_ << " failed / " << (bound_ ? "<=" : "") << total_;
  if (best_) line << "  best " << format_significant(*best_, 4);
  if (ran_ > 0) line << "  ETA " << clock_text(eta_seconds());
  line << "\x1b[K";  // clear what a longer earlier line left to the right
  *log_ << line.str() << std::flush;
  drawn_ = true;
}

void CampaignProgress::say(const std::string& line) {
  if (!log_) return;
  *log_ << (bar_ && drawn_ ? "\r\x1b[K" : "") + line + '\n';
  if (bar_) draw();
}

void CampaignProgress::finish() {
  if (bar_ && drawn_) *log_ << '\n' << std::flush;
  drawn_ = false;
}

}  // namespace demcal::calibration
