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

constexpr std::array<ExportedRelation, 9> kExported = {{
    {"ranking", "rank"},
    {"study", "id"},
    {"points", "id"},
    {"trials", "id"},
    {"measurements", "trial_id, name"},
    {"series", "trial_id, name"},
    {"scores", "point_id, name"},
    {"point_scores", "point_id"},
    {"optimizer_runs", "id"},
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
    const std::string file = (std::filesystem::path(directory) / relation.name).string() + ".csv";
    const std::string sql =
        std::string("SELECT * FROM ") + relation.name + " ORDER BY " + relation.order_by;
    write_query_csv(connection_, sql, file);
  }
}

}  // namespace demcal::db
