#pragma once
// Shared fixtures for the results-store tests: a private temporary directory per test and a
// small design (study, points, trials) to run the store against.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

#include "db/store.hpp"

namespace demcal::db::testing {

// A directory under the system temp dir, unique to this process and test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "demcal_db_";
    if (info) name += std::string(info->test_suite_name()) + "_" + info->name() + "_";
    name += std::to_string(::getpid()) + "_" + std::to_string(counter++);
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline std::string read_bytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_bytes(const std::string& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << bytes;
}

inline PointRecord make_point(const std::string& hash, double stiffness) {
  PointRecord point;
  point.hash = hash;
  point.normal = "hertz";
  point.tangential = "mindlin";
  point.adhesion = "none";
  point.rolling = "constant_torque";
  point.parameters = {{"youngs_modulus", stiffness}, {"friction", 0.5}};
  return point;
}

inline std::int64_t scalar_int(Store& store, const std::string& sql) {
  Statement statement = store.connection().prepare(sql);
  EXPECT_TRUE(statement.step()) << sql;
  return statement.column_int64(0);
}

// A store with one study; points and trials are added by the tests that need them.
struct StoreFixture : ::testing::Test {
  TempDir dir;
  std::string path = dir.file("results.sqlite");
  Store store = Store::open(path, OpenMode::create_or_open);
  std::int64_t study = store.ensure_study("angle of repose", {{"name", "aor"}}, "study-hash");

  std::int64_t add_point(const std::string& hash, double stiffness = 1e7) {
    return store.ensure_point(study, make_point(hash, stiffness));
  }
};

}  // namespace demcal::db::testing
