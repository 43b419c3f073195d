#include "db/schema.hpp"

#include <sqlite3.h>

#include <array>
#include <string>

#include "db/file_check.hpp"
#include "db/transaction.hpp"

namespace demcal::db {

namespace {

// Timestamps are REAL unix seconds everywhere (lease_until must be, to compare with `now`), so a
// morning query can write datetime(created_at, 'unixepoch') uniformly.
#define DEMCAL_NOW "((julianday('now') - 2440587.5) * 86400.0)"

// Version 1: the whole initial layout. Results tables have no ON DELETE actions on purpose:
// nothing in demcal deletes results, and foreign keys make any stray DELETE fail loudly.
constexpr const char* kVersion1 = R"sql(
CREATE TABLE study (
  id         INTEGER PRIMARY KEY,
  name       TEXT NOT NULL,
  json       TEXT NOT NULL CHECK (json_valid(json)),
  hash       TEXT NOT NULL UNIQUE,
  created_at REAL NOT NULL DEFAULT )sql" DEMCAL_NOW R"sql(
);

CREATE TABLE points (
  id             INTEGER PRIMARY KEY,
  study_id       INTEGER NOT NULL REFERENCES study(id),
  hash           TEXT NOT NULL UNIQUE,
  normal         TEXT NOT NULL,
  tangential     TEXT NOT NULL,
  adhesion       TEXT NOT NULL,
  rolling        TEXT NOT NULL,
  parameters     TEXT NOT NULL
                 CHECK (json_valid(parameters) AND json_type(parameters) = 'object'),
  fidelity_level INTEGER NOT NULL DEFAULT 0,
  created_at     REAL NOT NULL DEFAULT )sql" DEMCAL_NOW R"sql(
);
CREATE INDEX points_by_study ON points(study_id);

CREATE TABLE trials (
  id                  INTEGER PRIMARY KEY,
  point_id            INTEGER NOT NULL REFERENCES points(id),
  replicate           INTEGER NOT NULL CHECK (replicate >= 0),
  fidelity            INTEGER NOT NULL DEFAULT 0,
  status              TEXT NOT NULL DEFAULT 'pending'
                      CHECK (status IN ('pending', 'running', 'complete', 'failed', 'unstable')),
  reason              TEXT,
  seed                INTEGER NOT NULL,
  hash                TEXT NOT NULL UNIQUE,
  wall_seconds        REAL,
  particles           INTEGER,
  steps               INTEGER,
  worker              TEXT,
  lease_until         REAL,
  started_at          REAL,
  finished_at         REAL,
  resolved_parameters TEXT CHECK (resolved_parameters IS NULL OR json_valid(resolved_parameters)),
  scene               TEXT,
  attempts            INTEGER NOT NULL DEFAULT 0,
  created_at          REAL NOT NULL DEFAULT )sql" DEMCAL_NOW R"sql(
);
CREATE INDEX trials_by_point ON trials(point_id);
-- Serves claim_next_trial (status = 'pending' ORDER BY id) and trial_counts.
CREATE INDEX trials_by_status ON trials(status, id);

CREATE TABLE measurements (
  trial_id INTEGER NOT NULL REFERENCES trials(id),
  name     TEXT NOT NULL CHECK (length(name) > 0),
  value    REAL,
  PRIMARY KEY (trial_id, name)
) WITHOUT ROWID;
CREATE INDEX measurements_by_name ON measurements(name);

CREATE TABLE series (
  trial_id INTEGER NOT NULL REFERENCES trials(id),
  name     TEXT NOT NULL CHECK (length(name) > 0),
  json     TEXT NOT NULL CHECK (json_valid(json)),
  PRIMARY KEY (trial_id, name)
);

CREATE TABLE scores (
  point_id INTEGER NOT NULL REFERENCES points(id),
  name     TEXT NOT NULL CHECK (length(name) > 0),
  value    REAL,
  passed   INTEGER NOT NULL CHECK (passed IN (0, 1)),
  low      REAL,
  high     REAL,
  PRIMARY KEY (point_id, name)
) WITHOUT ROWID;

CREATE TABLE point_scores (
  point_id        INTEGER PRIMARY KEY REFERENCES points(id),
  criteria_passed INTEGER NOT NULL CHECK (criteria_passed >= 0),
  criteria_total  INTEGER NOT NULL CHECK (criteria_total >= criteria_passed),
  objective       REAL,
  replicates      INTEGER NOT NULL CHECK (replicates >= 0),
  wall_seconds    REAL NOT NULL DEFAULT 0,
  updated_at      REAL NOT NULL DEFAULT )sql" DEMCAL_NOW R"sql(
);

-- Best first. A point whose objective could not be computed (NULL) ranks after every point with
-- the same number of passed criteria, not before them as a bare ASC would put it.
CREATE VIEW ranking AS
SELECT ROW_NUMBER() OVER (ORDER BY s.criteria_passed DESC, s.objective ASC NULLS LAST,
                                   s.point_id ASC) AS rank,
       p.id AS point_id,
       p.normal,
       p.tangential,
       p.adhesion,
       p.rolling,
       p.parameters,
       s.criteria_passed,
       s.criteria_total,
       s.objective,
       s.replicates,
       s.wall_seconds,
       p.fidelity_level
FROM point_scores AS s
JOIN points AS p ON p.id = s.point_id
ORDER BY rank;

-- Per point and measurement: the mean over the point's complete trials, ignoring NULL (non-finite)
-- values, and how many values went into it.
CREATE VIEW measurement_means AS
SELECT t.point_id AS point_id,
       m.name AS name,
       AVG(m.value) AS mean,
       COUNT(m.value) AS count
FROM measurements AS m
JOIN trials AS t ON t.id = m.trial_id
WHERE t.status = 'complete'
GROUP BY t.point_id, m.name;
)sql";

// Version 2: optimizer campaigns. One row per study and model combination that an optimiser ran
// on; rewritten as the optimiser goes (its evaluations themselves are ordinary points and
// trials). Derived data: replaying the campaign rebuilds it from the stored trials.
constexpr const char* kVersion2 = R"sql(
CREATE TABLE optimizer_runs (
  id             INTEGER PRIMARY KEY,
  study_id       INTEGER NOT NULL REFERENCES study(id),
  normal         TEXT NOT NULL,
  tangential     TEXT NOT NULL,
  adhesion       TEXT NOT NULL,
  rolling        TEXT NOT NULL,
  method         TEXT NOT NULL,
  status         TEXT NOT NULL
                 CHECK (status IN ('converged', 'max_evaluations', 'stopped', 'failed')),
  message        TEXT,
  evaluations    INTEGER NOT NULL CHECK (evaluations >= 0),
  best_point_id  INTEGER REFERENCES points(id),
  best_objective REAL,
  result         TEXT NOT NULL CHECK (json_valid(result)),
  updated_at     REAL NOT NULL DEFAULT )sql" DEMCAL_NOW R"sql(,
  UNIQUE (study_id, normal, tangential, adhesion, rolling)
);
)sql";

// Version 3: fidelity ladders. Per trial its CPU time and particle-steps (added columns, NULL in
// trials stored before), and a view comparing every point's measurement means with those of
// the same point at level 0 (same study, models and parameters, fidelity_level 0). The view is
// derived from the stored trials, so it is right for any store, also one still being written.
constexpr const char* kVersion3 = R"sql(
ALTER TABLE trials ADD COLUMN cpu_seconds REAL;
ALTER TABLE trials ADD COLUMN particle_steps INTEGER;

CREATE VIEW fidelity_errors AS
WITH values_by_point AS (
  SELECT p.id AS point_id, p.study_id, p.normal, p.tangential, p.adhesion, p.rolling, p.parameters,
         p.fidelity_level, m.name, m.value
  FROM measurements AS m
  JOIN trials AS t ON t.id = m.trial_id
  JOIN points AS p ON p.id = t.point_id
  WHERE t.status = 'complete' AND m.value IS NOT NULL
),
means AS (
  SELECT point_id, study_id, normal, tangential, adhesion, rolling, parameters, fidelity_level, name,
         AVG(value) AS mean, COUNT(*) AS n
  FROM values_by_point
  GROUP BY point_id, name
),
stats AS (
  SELECT a.*,
         CASE WHEN a.n > 1 THEN
           sqrt((SELECT SUM((v.value - a.mean) * (v.value - a.mean)) FROM values_by_point AS v
                 WHERE v.point_id = a.point_id AND v.name = a.name) / (a.n - 1) / a.n)
         END AS standard_error
  FROM means AS a
),
costs AS (
  SELECT point_id, AVG(wall_seconds) AS wall_seconds, AVG(cpu_seconds) AS cpu_seconds,
         AVG(COALESCE(particle_steps, particles * steps)) AS particle_steps
  FROM trials
  WHERE status = 'complete'
  GROUP BY point_id
)
SELECT s.point_id, s.fidelity_level, s.name, s.mean, s.standard_error, s.n AS replicates,
       r.point_id AS reference_point_id, r.mean AS reference_mean,
       r.standard_error AS reference_standard_error,
       CASE WHEN r.mean <> 0 THEN abs(s.mean - r.mean) / abs(r.mean) END AS error,
       c.wall_seconds, c.cpu_seconds, c.particle_steps
FROM stats AS s
JOIN stats AS r
  ON r.study_id = s.study_id AND r.fidelity_level = 0 AND r.name = s.name AND r.normal = s.normal
 AND r.tangential = s.tangential AND r.adhesion = s.adhesion AND r.rolling = s.rolling
 AND r.parameters = s.parameters
JOIN costs AS c ON c.point_id = s.point_id;
)sql";

// Version 4: provenance. Each finished trial names the demcal that ran it (version, git commit) and
// that build's results key (a hash of the sources and flags that make a trial's numbers, see
// cmake/build_info.cmake): added columns, NULL in trials stored before and in unfinished ones. The
// `builds` view says which trials came from which build; a resumed campaign compares its own key with
// the stored ones there.
constexpr const char* kVersion4 = R"sql(
ALTER TABLE trials ADD COLUMN demcal_version TEXT;
ALTER TABLE trials ADD COLUMN demcal_commit TEXT;
ALTER TABLE trials ADD COLUMN results_key TEXT;

CREATE VIEW builds AS
SELECT results_key, demcal_version, demcal_commit,
       COUNT(*) AS trials,
       MIN(id) AS first_trial_id,
       MAX(id) AS last_trial_id,
       MIN(finished_at) AS first_finished_at,
       MAX(finished_at) AS last_finished_at
FROM trials
WHERE status IN ('complete', 'failed', 'unstable')
GROUP BY results_key, demcal_version, demcal_commit
ORDER BY MIN(id);
)sql";

// Version 5: studies of stages (calibration/study/stages.hpp). One row per study a staged campaign
// ran: a stage without "from" is one study, a stage with one runs a study per model combination,
// holding the values it took from the best point of its "from" stage. `status` says whether that
// study finished, so a restart goes straight on to the next stage; `best` keeps each combination's
// best point, which the next stage takes its values from.
constexpr const char* kVersion5 = R"sql(
CREATE TABLE stages (
  id            INTEGER PRIMARY KEY,
  staged_name   TEXT NOT NULL,
  staged_hash   TEXT NOT NULL,
  stage         TEXT NOT NULL,
  position      INTEGER NOT NULL CHECK (position >= 0),
  study_id      INTEGER NOT NULL UNIQUE REFERENCES study(id),
  from_stage    TEXT,
  from_point_id INTEGER REFERENCES points(id),
  inherited     TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(inherited)),
  status        TEXT NOT NULL CHECK (status IN ('running', 'finished')),
  best          TEXT CHECK (best IS NULL OR json_valid(best)),
  updated_at    REAL NOT NULL DEFAULT )sql" DEMCAL_NOW R"sql(
);
CREATE INDEX stages_by_hash ON stages(staged_hash, position);

-- The ranking within each stage: the points of its studies, best first.
CREATE VIEW stage_ranking AS
SELECT st.position AS stage_position,
       st.stage AS stage,
       ROW_NUMBER() OVER (PARTITION BY st.position ORDER BY r.rank) AS stage_rank,
       r.*
FROM ranking AS r
JOIN points AS p ON p.id = r.point_id
JOIN stages AS st ON st.study_id = p.study_id
ORDER BY st.position, stage_rank;
)sql";

// Version 6: each measurement of a study with conditions beside its condition, the condition's
// values (JSON) and its name without the condition's prefix ("w21.repose_angle_deg": condition w21,
// measurement repose_angle_deg). From the stored study's "conditions"; studies without any add no row.
constexpr const char* kVersion6 = R"sql(
CREATE VIEW condition_measurements AS
SELECT m.trial_id AS trial_id,
       t.point_id AS point_id,
       json_extract(c.value, '$.name') AS condition,
       json_extract(c.value, '$.values') AS condition_values,
       substr(m.name, length(json_extract(c.value, '$.name')) + 2) AS measurement,
       m.value AS value
FROM measurements AS m
JOIN trials AS t ON t.id = m.trial_id
JOIN points AS p ON p.id = t.point_id
JOIN study AS s ON s.id = p.study_id
JOIN json_each(s.json, '$.conditions') AS c
WHERE substr(m.name, 1, length(json_extract(c.value, '$.name')) + 1) = json_extract(c.value, '$.name') || '.';
)sql";

#undef DEMCAL_NOW

void migrate_0_to_1(Connection& connection) { connection.exec(kVersion1); }
void migrate_1_to_2(Connection& connection) { connection.exec(kVersion2); }
void migrate_2_to_3(Connection& connection) { connection.exec(kVersion3); }
void migrate_3_to_4(Connection& connection) { connection.exec(kVersion4); }
void migrate_4_to_5(Connection& connection) { connection.exec(kVersion5); }
void migrate_5_to_6(Connection& connection) { connection.exec(kVersion6); }

using Migration = void (*)(Connection&);

// Entry i takes a store from version i to version i + 1. Version 2 is one more entry here and
// never an edit of an existing one: files written by older builds must migrate the same way.
constexpr std::array<Migration, 6> kMigrations = {&migrate_0_to_1, &migrate_1_to_2, &migrate_2_to_3,
                                                  &migrate_3_to_4, &migrate_4_to_5, &migrate_5_to_6};
static_assert(kMigrations.size() == kSchemaVersion, "one migration per schema version");

std::int64_t read_pragma_int(Connection& connection, const char* pragma) {
  Statement statement = connection.prepare(std::string("PRAGMA ") + pragma);
  if (!statement.step()) {
    throw DbError(connection.file(), std::string("PRAGMA ") + pragma + " returned nothing");
  }
  return statement.column_int64(0);
}

// A version-0 file may only be initialised when nothing else lives in it: inspect_store_file()
// already refused foreign files, and this re-check inside the write lock closes the window in
// which another program could have created one at the same path.
bool is_blank(Connection& connection) {
  if (read_application_id(connection) != 0) return false;
  Statement objects = connection.prepare("SELECT count(*) FROM sqlite_schema");
  return objects.step() && objects.column_int64(0) == 0;
}

}  // namespace

const std::vector<std::string>& required_tables() {
  static const std::vector<std::string> tables = {"study",  "points", "trials",      "measurements",
                                                  "series", "scores", "point_scores"};
  return tables;
}

std::int64_t read_user_version(Connection& connection) {
  return read_pragma_int(connection, "user_version");
}

std::int64_t read_application_id(Connection& connection) {
  return read_pragma_int(connection, "application_id");
}

std::string newer_schema_message(std::int64_t found_version) {
  return "results store has schema version " + std::to_string(found_version) +
         ", newer than this build of demcal supports (" + std::to_string(kSchemaVersion) +
         "); use a newer demcal";
}

void configure_connection(Connection& connection) {
  // The campaign runner is the only writer, but a morning `sqlite3` session or an export may hold
  // a lock briefly; wait for it rather than failing a trial's write.
  if (sqlite3_busy_timeout(connection.raw(), 5000) != SQLITE_OK) {
    throw DbError(connection.file(), "cannot set busy timeout", sqlite3_errmsg(connection.raw()));
  }
  connection.exec("PRAGMA foreign_keys = ON");
  // 64 MiB of page cache (the default is 2 MiB): enqueueing a 100,000-trial design in one
  // transaction otherwise spills dirty pages to the WAL over and over.
  connection.exec("PRAGMA cache_size = -65536");
  // Statement journals of the savepoints and the sorts of the ranking's queries stay in memory
  // instead of a file created and deleted in /var/tmp several times a second (they are small).
  connection.exec("PRAGMA temp_store = MEMORY");
}

void enable_write_ahead_log(Connection& connection) {
  Statement journal = connection.prepare("PRAGMA journal_mode = WAL");
  const std::string mode = journal.step() ? journal.column_text(0) : std::string();
  journal.reset();
  if (mode != "wal") {
    throw DbError(connection.file(),
                  "cannot switch to WAL journal mode (SQLite kept \"" + mode +
                      "\"; is the file on a network file system?)");
  }
  // With WAL, NORMAL never corrupts the file on power loss; it may only drop the last commits,
  // which resume then re-runs as pending trials.
  connection.exec("PRAGMA synchronous = NORMAL");
}

void migrate_to_current(Connection& connection) {
  WriteTransaction transaction(connection);
  // Read inside the write lock: the version the migrations start from cannot change under us.
  const std::int64_t version = read_user_version(connection);
  if (version > kSchemaVersion) throw DbError(connection.file(), newer_schema_message(version));
  if (version == kSchemaVersion) return;  // nothing to do; the guard ends the empty transaction
  if (version == 0 && !is_blank(connection)) {
    throw DbError(connection.file(), kForeignSqliteMessage);
  }
  for (std::int64_t v = version; v < kSchemaVersion; ++v) {
    kMigrations[static_cast<std::size_t>(v)](connection);
  }
  if (version == 0) connection.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
  connection.exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
  transaction.commit();
}

}  // namespace demcal::db
