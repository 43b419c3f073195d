// CSV export: one file per table and the ranking, header rows, RFC 4180 quoting.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "db/csv_writer.hpp"
#include "db/store.hpp"
#include "test_support.hpp"

namespace demcal::db {
namespace {

using testing::read_bytes;
using testing::StoreFixture;

std::string first_line(const std::string& text) { return text.substr(0, text.find("\r\n")); }

using StoreExport = StoreFixture;

TEST(CsvField, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field(" padded"), "\" padded\"");
}

TEST_F(StoreExport, WritesEveryTableWithHeadersAndQuotedJson) {
  PointRecord point = testing::make_point("p1", 1e7);
  point.parameters = {{"friction", 0.5}, {"note", "say \"hi\", twice"}};
  const std::int64_t p = store.ensure_point(study, point);
  const std::int64_t t = store.ensure_trial(p, 0, 0, 7, "t1");
  TrialResult result;
  result.trial_id = t;
  result.status = TrialStatus::complete;
  result.finished_at = 100.0;
  result.measurements = {{"angle_of_repose", 0.1}, {"bad", std::nan("")}};
  store.finish_trial(result);
  store.write_point_scores(p, {{"angle_of_repose", 0.1, true, 0.0, 1.0}}, {1, 1, 0.1, 1, 2.0});

  const std::string out = dir.file("export/nested");
  store.export_csv(out);

  for (const char* name : {"ranking", "study", "points", "trials", "measurements", "series",
                           "scores", "point_scores", "optimizer_runs", "fidelity_errors"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + name + ".csv")) << name;
    EXPECT_FALSE(std::filesystem::exists(out + "/" + name + ".csv.partial")) << name;
  }
  const std::string ranking = read_bytes(out + "/ranking.csv");
  EXPECT_EQ(first_line(ranking),
            "rank,point_id,normal,tangential,adhesion,rolling,parameters,criteria_passed,"
            "criteria_total,objective,replicates,wall_seconds,fidelity_level");
  // The JSON object is one field: quoted, with its quotes doubled.
  const std::string quoted_parameters =
      R"("{""friction"":0.5,""note"":""say \""hi\"", twice""}")";
  EXPECT_NE(ranking.find("1," + std::to_string(p) + ",hertz,mindlin,none,constant_torque," +
                         quoted_parameters + ",1,1,0.1,1,2,0\r\n"),
            std::string::npos)
      << ranking;

  const std::string points = read_bytes(out + "/points.csv");
  EXPECT_EQ(first_line(points).rfind("id,study_id,hash,normal,tangential,adhesion,rolling,"
                                     "parameters,fidelity_level,created_at",
                                     0),
            0u);
  EXPECT_NE(points.find(quoted_parameters), std::string::npos);

  EXPECT_EQ(read_bytes(out + "/measurements.csv"),
            "trial_id,name,value\r\n" + std::to_string(t) + ",angle_of_repose,0.1\r\n" +
                std::to_string(t) + ",bad,\r\n");
  EXPECT_EQ(first_line(read_bytes(out + "/trials.csv")).rfind("id,point_id,replicate,", 0), 0u);
  EXPECT_EQ(first_line(read_bytes(out + "/scores.csv")), "point_id,name,value,passed,low,high");
  EXPECT_EQ(read_bytes(out + "/series.csv"), "trial_id,name,json\r\n");

  // Exporting again overwrites in place with identical content.
  store.export_csv(out);
  EXPECT_EQ(read_bytes(out + "/ranking.csv"), ranking);
}

TEST_F(StoreExport, WorksOnAReadOnlyStore) {
  add_point("p1");
  Store reader = Store::open(path, OpenMode::read_only);
  reader.export_csv(dir.file("ro"));
  EXPECT_TRUE(std::filesystem::exists(dir.file("ro/points.csv")));
}

}  // namespace
}  // namespace demcal::db
