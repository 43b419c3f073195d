#include "db/trial_rows.hpp"

#include "db/value_binding.hpp"

namespace demcal::db {

TrialRecord read_trial_row(const Statement& s, int first) {
  int c = first;
  TrialRecord t;
  t.id = s.column_int64(c++);
  t.point_id = s.column_int64(c++);
  t.replicate = static_cast<int>(s.column_int64(c++));
  t.fidelity = static_cast<int>(s.column_int64(c++));
  t.status = parse_trial_status(s.column_text(c++));
  t.reason = s.column_text(c++);
  t.seed = s.column_int64(c++);
  t.hash = s.column_text(c++);
  t.wall_seconds = s.column_optional_double(c++);
  t.particles = s.column_optional_int64(c++);
  t.steps = s.column_optional_int64(c++);
  t.worker = s.column_text(c++);
  t.lease_until = s.column_optional_double(c++);
  t.started_at = s.column_optional_double(c++);
  t.finished_at = s.column_optional_double(c++);
  t.resolved_parameters = column_json(s, c++);
  t.scene = s.column_text(c++);
  t.attempts = static_cast<int>(s.column_int64(c++));
  t.build.version = s.column_text(c++);
  t.build.commit = s.column_text(c++);
  t.build.results_key = s.column_text(c++);
  return t;
}

}  // namespace demcal::db
