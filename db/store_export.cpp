// CSV export of every table and the ranking view, from one consistent snapshot.
#include <array>
#include <filesystem>
#include <system_error>

#include "db/csv_writer.hpp"
#include "db/store.hpp"
#include "db/transaction.hpp"

namespace demcal::db {

namespace {

struct ExportedRelation {
  const char* name;
  const char* order_by;  // fixed row order, so two exports of one store are identical files
};

constexpr std::array<ExportedRelation, 14> kExported = {{
    {"ranking", "rank"},
    {"study", "id"},
    {"points", "id"},
    {"trials", "id"},
    {"measurements", "trial_id, name"},
    {"series", "trial_id, name"},
    {"scores", "point_id, name"},
    {"point_scores", "point_id"},
    {"optimizer_runs", "id"},
    {"fidelity_errors", "point_id, name"},
    {"builds", "first_trial_id"},
    {"stages", "id"},
    {"stage_ranking", "stage_position, stage_rank"},
    {"condition_measurements", "trial_id, condition, measurement"},
}};

}  // namespace

void Store::export_csv(const std::string& directory) const {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) {
    throw DbError(path(), "cannot create export directory " + directory + ": " + ec.message());
  }
  ReadTransaction snapshot(connection_);
  for (const ExportedRelation& relation : kExported) {
    // A store of an older version opened read-only was not migrated: export what it has.
    Statement exists = connection_.prepare("SELECT count(*) FROM sqlite_schema WHERE name = ?");
    exists.bind_text(1, relation.name);
    if (!exists.step() || exists.column_int64(0) == 0) continue;
    const std::string file = (std::filesystem::path(directory) / relation.name).string() + ".csv";
    const std::string sql =
        std::string("SELECT * FROM ") + relation.name + " ORDER BY " + relation.order_by;
    write_query_csv(connection_, sql, file);
  }
}

}  // namespace demcal::db
