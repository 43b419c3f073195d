// The results key (cmake/build_info.cmake) changes with what makes a trial's numbers and with nothing
// else: a docs, tests or report commit keeps it, so it does not stop a resumed campaign; a kernel
// source or a compiler flag changes it. Runs the build's own script on a copy of the sources.
#include <gtest/gtest.h>

#include "app_test_support.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

class ResultsKey : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("demcal_results_key_" + std::to_string(getpid()));
    fs::remove_all(root_);
    for (const char* dir : {"kernel", "doe", "calibration", "cmake", "docs", "tests/app"}) {
      fs::create_directories((root_ / dir).parent_path());
      fs::copy(fs::path(DEMCAL_SOURCE_DIR) / dir, root_ / dir, fs::copy_options::recursive);
    }
  }
  void TearDown() override { fs::remove_all(root_); }

  // The key the build script writes for the copy, compiled with `flags`.
  std::string key(const std::string& flags = "-O3") {
    const fs::path out = root_ / "build_info.cpp";
    const std::string cmd = "cmake -DSOURCE_DIR=" + root_.string() + " -DOUTPUT=" + out.string() +
                            " -DVERSION=0.1.0 -DBUILD_TYPE=Release '-DCOMPILER=GNU 12' '-DFLAGS=" + flags +
                            "' -P " + DEMCAL_SOURCE_DIR + "/cmake/build_info.cmake";
    const auto r = demcal::app_test::run_shell(cmd);
    EXPECT_EQ(r.code, 0) << r.out;
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    std::smatch m;
    const std::string s = text.str();
    EXPECT_TRUE(std::regex_search(s, m, std::regex("results_key\\(\\) \\{ return \"([0-9a-f]{16})\"")));
    return m.size() > 1 ? m[1].str() : std::string();
  }

  void append(const std::string& file, const std::string& text) { std::ofstream(root_ / file, std::ios::app) << text; }

  fs::path root_;
};

TEST_F(ResultsKey, KeptByDocsTestsAndReportEdits) {
  const std::string before = key();
  append("docs/studies.md", "\nA new paragraph.\n");
  append("tests/app/test_cli.cpp", "\n// a new test comment\n");
  append("calibration/report/report_html.cpp", "\n// a report change\n");
  EXPECT_EQ(key(), before);
}

TEST_F(ResultsKey, ChangedByAKernelSourceOrAFlag) {
  const std::string before = key();
  EXPECT_NE(key("-O3 -ffast-math"), before);
  append("kernel/contact/normal/hertz.hpp", "\n// any change to a force law\n");
  EXPECT_NE(key(), before);
}

}  // namespace
