// Queries on a campaign's store: rank, show, builds and export. They open the store read-only, so they
// can run while a campaign is writing it (WAL).
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "calibration/campaign/build_check.hpp"
#include "db/store.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/common/format.hpp"

namespace demcal::app {

namespace {

std::string num(double v, int digits = 6) { return format_significant(v, digits); }

std::string opt_num(const std::optional<double>& v, int precision = 6) { return v ? num(*v, precision) : "-"; }

nlohmann::json row_json(const db::RankingRow& r) {
  return {{"rank", r.rank},
          {"point_id", r.point_id},
          {"normal", r.normal},
          {"tangential", r.tangential},
          {"adhesion", r.adhesion},
          {"rolling", r.rolling},
          {"parameters", r.parameters},
          {"criteria_passed", r.criteria_passed},
          {"criteria_total", r.criteria_total},
          {"objective", r.objective ? nlohmann::json(*r.objective) : nlohmann::json()},
          {"replicates", r.replicates},
          {"wall_seconds", r.wall_seconds},
          {"fidelity_level", r.fidelity_level}};
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

db::Store open_store(const std::string& path) {
  return db::Store::open(path, db::OpenMode::read_only);
}

}  // namespace

// The study ids of stage `name` in a store of a study of stages; an error naming the stages there is.
std::vector<std::int64_t> stage_studies(const db::Store& store, const std::string& path, const std::string& name) {
  db::Statement has = store.connection().prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'stages'");
  if (!has.step()) throw InputError(path + ": --stage: this store holds no stages (a study without \"stages\")");
  std::vector<std::int64_t> ids;
  db::Statement q = store.connection().prepare("SELECT study_id FROM stages WHERE stage = ? ORDER BY study_id");
  q.bind_text(1, name);
  while (q.step()) ids.push_back(q.column_int64(0));
  if (!ids.empty()) return ids;
  std::string known;
  db::Statement all = store.connection().prepare("SELECT stage FROM stages GROUP BY stage ORDER BY MIN(position)");
  while (all.step()) known += (known.empty() ? "" : ", ") + all.column_text(0);
  throw InputError(path + ": --stage: no stage named '" + name + "'; the store's stages: " +
                   (known.empty() ? std::string("none yet") : known));
}

void print_ranking_table(std::ostream& out, const std::vector<db::RankingRow>& rows) {
  const std::vector<std::string> head{"rank", "point", "normal", "tangential", "adhesion", "rolling",
                                      "passed", "objective", "reps", "wall_s", "level", "parameters"};
  std::vector<std::vector<std::string>> cells{head};
  for (const auto& r : rows)
    cells.push_back({std::to_string(r.rank), std::to_string(r.point_id), r.normal, r.tangential, r.adhesion, r.rolling,
                     std::to_string(r.criteria_passed) + "/" + std::to_string(r.criteria_total),
                     opt_num(r.objective, 4), std::to_string(r.replicates), num(r.wall_seconds, 3),
                     std::to_string(r.fidelity_level), r.parameters.dump()});
  std::vector<std::size_t> width(head.size(), 0);
  for (const auto& row : cells)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  for (const auto& row : cells) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      out << row[c];
      if (c + 1 < row.size()) out << std::string(width[c] - row[c].size() + 2, ' ');
    }
    out << '\n';
  }
  if (rows.empty()) out << "(no scored points yet)\n";
}

int rank(const Args& args) {
  std::string path, format = "table", stage;
  int top = -1;
  for (std::size_t k = 0; k < args.size(); ++k) {
    if ((args[k] == "--top" || args[k] == "--stage") && k + 1 == args.size())
      throw InputError(args[k] + ": expected " + (args[k] == "--top" ? "a number" : "a stage name") + " after it");
    if (args[k] == "--top" && k + 1 < args.size()) {
      try {
        top = std::stoi(args[++k]);
      } catch (const std::exception&) {
        top = 0;
      }
      if (top < 1) throw InputError("--top: expected a whole number >= 1, got '" + args[k] + "'");
    } else if (args[k] == "--stage" && k + 1 < args.size()) {
      stage = args[++k];
    } else if (args[k] == "--csv" || args[k] == "--json") {
      format = args[k].substr(2);
    } else if (path.empty() && !args[k].starts_with("--")) {
      path = args[k];
    } else {
      throw InputError("usage: demcal rank DB [--top N] [--stage NAME] [--csv|--json]; unexpected '" + args[k] + "'");
    }
  }
  if (path.empty()) throw InputError("usage: demcal rank DB [--top N] [--stage NAME] [--csv|--json]");
  const db::Store store = open_store(path);
  const auto rows = stage.empty() ? store.ranking(top) : store.ranking_of_studies(stage_studies(store, path, stage), top);
  if (format == "json") {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& r : rows) list.push_back(row_json(r));
    std::cout << list.dump(2) << '\n';
  } else if (format == "csv") {
    std::cout << "rank,point_id,normal,tangential,adhesion,rolling,parameters,criteria_passed,criteria_total,"
                 "objective,replicates,wall_seconds,fidelity_level\n";
    for (const auto& r : rows)
      std::cout << r.rank << ',' << r.point_id << ',' << csv_field(r.normal) << ',' << csv_field(r.tangential) << ','
                << csv_field(r.adhesion) << ',' << csv_field(r.rolling) << ',' << csv_field(r.parameters.dump()) << ','
                << r.criteria_passed << ',' << r.criteria_total << ','
                << (r.objective ? num(*r.objective, 17) : std::string()) << ',' << r.replicates << ','
                << num(r.wall_seconds, 17) << ',' << r.fidelity_level << '\n';
  } else {
    print_ranking_table(std::cout, rows);
  }
  return 0;
}

int show(const Args& args) {
  if (args.size() != 2) throw InputError("usage: demcal show DB POINT");
  std::int64_t id = 0;
  try {
    id = std::stoll(args[1]);
  } catch (const std::exception&) {
    throw InputError("demcal show: POINT: expected a point id (a whole number), got '" + args[1] + "'");
  }
  const db::Store store = open_store(args[0]);
  const db::PointDetail d = store.show_point(id);
  const db::PointRecord& p = d.point.record;
  std::cout << "point " << id << ": " << p.normal << ' ' << p.tangential << ' ' << p.adhesion << ' ' << p.rolling
            << "  parameters " << p.parameters.dump() << '\n';
  if (d.summary)
    std::cout << "passed " << d.summary->criteria_passed << '/' << d.summary->criteria_total << "  objective "
              << opt_num(d.summary->objective) << "  replicates " << d.summary->replicates << "  wall "
              << num(d.summary->wall_seconds, 3) << " s\n";
  if (!d.scores.empty()) std::cout << "scores:\n";
  for (const auto& s : d.scores)
    std::cout << "  " << s.name << " = " << opt_num(s.value) << "  in [" << opt_num(s.low) << ", " << opt_num(s.high)
              << "]  " << (s.passed ? "pass" : "fail") << '\n';
  for (const auto& t : d.trials) {
    std::cout << "trial " << t.trial.id << " rep " << t.trial.replicate << ": " << db::to_string(t.trial.status);
    if (t.trial.wall_seconds) std::cout << ' ' << num(*t.trial.wall_seconds, 3) << " s";
    std::cout << "  seed " << t.trial.seed << "  attempts " << t.trial.attempts;
    if (!t.trial.build.results_key.empty())
      std::cout << "  build " << t.trial.build.version << ' ' << t.trial.build.commit << " key " << t.trial.build.results_key;
    if (!t.trial.reason.empty()) std::cout << "  reason: " << t.trial.reason;
    std::cout << '\n';
    for (const auto& m : t.measurements) std::cout << "  " << m.name << " = " << opt_num(m.value, 9) << '\n';
  }
  return 0;
}

int builds(const Args& args) {
  if (args.size() != 1) throw InputError("usage: demcal builds DB");
  for (const std::string& line : calibration::describe_builds(open_store(args[0]).builds())) std::cout << line << '\n';
  return 0;
}

int export_results(const Args& args) {
  if (args.size() != 3 || args[1] != "--csv") throw InputError("usage: demcal export DB --csv DIR");
  open_store(args[0]).export_csv(args[2]);
  std::cerr << "demcal export: wrote ranking.csv, study.csv, points.csv, trials.csv, measurements.csv, series.csv, "
               "scores.csv, point_scores.csv, optimizer_runs.csv, fidelity_errors.csv, builds.csv, stages.csv and "
               "stage_ranking.csv (those the store has) to "
            << args[2] << '\n';
  return 0;
}

}  // namespace demcal::app
