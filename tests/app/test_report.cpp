// demcal report DB --html FILE on a real campaign (the quickstart study): the page holds the ranking
// of every point, the pass/fail matrix and plots with data; and in headless Chromium (when installed,
// as .ci/run installs it) the page loads without console errors and its SVG plots draw points.
#include <gtest/gtest.h>

#include "app_test_support.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

using demcal::app_test::Result;

Result shell(const std::string& cmd) { return demcal::app_test::run_shell(cmd); }

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// One quickstart campaign and its report, shared by the tests below.
struct ReportFixture : ::testing::Test {
  static fs::path dir() { return fs::temp_directory_path() / ("demcal_report_test_" + std::to_string(getpid())); }
  static void SetUpTestSuite() {
    fs::create_directories(dir());
    const std::string exe = DEMCAL_EXE;
    const Result run = shell(exe + " run " + std::string(DEMCAL_SOURCE_DIR) + "/studies/quickstart.json --db " +
                             (dir() / "qs.sqlite").string());
    ASSERT_EQ(run.code, 0) << run.out;
    const Result report = shell(exe + " report " + (dir() / "qs.sqlite").string() + " --html " + (dir() / "qs.html").string());
    ASSERT_EQ(report.code, 0) << report.out;
  }
};

TEST_F(ReportFixture, PageHoldsRankingMatrixAndPlotsWithData) {
  const std::string html = read(dir() / "qs.html");
  ASSERT_FALSE(html.empty());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("<script"), std::string::npos);  // self-contained: no scripts and
  EXPECT_EQ(html.find("src="), std::string::npos);     // no external resources
  // The quickstart has 10 points: a header row plus 10 in the ranking table.
  const size_t ranking = html.find("<table id=\"ranking\">");
  ASSERT_NE(ranking, std::string::npos);
  EXPECT_EQ(count(html.substr(ranking, html.find("</table>", ranking) - ranking), "<tr>"), 11);
  // Both tangential models appear in the pass/fail matrix, with passing and failing cells overall.
  const size_t matrix = html.find("<table id=\"matrix\">");
  ASSERT_NE(matrix, std::string::npos);
  const std::string m = html.substr(matrix, html.find("</table>", matrix) - matrix);
  EXPECT_NE(m.find("hertz + mindlin + none + constant_torque"), std::string::npos);
  EXPECT_NE(m.find("hertz + linear_spring_coulomb + none + constant_torque"), std::string::npos);
  // Every plot states how many points it drew; the cost plot has all 10 and response plots exist.
  const std::regex points("class=\"plot\" data-points=\"(\\d+)\"");
  int plots = 0, with_data = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), points); it != std::sregex_iterator(); ++it) {
    ++plots;
    with_data += std::stoi((*it)[1]) > 0;
  }
  EXPECT_GE(plots, 4);
  EXPECT_EQ(with_data, plots);
  EXPECT_NE(html.find("data-points=\"10\""), std::string::npos);
  EXPECT_NE(html.find("walls.tool.mean_force.x vs friction"), std::string::npos);
  // One fidelity level: one line where the speed-against-error plots would be.
  EXPECT_NE(html.find("One fidelity level in this store"), std::string::npos);
  EXPECT_EQ(html.find("<figure class=\"speed-error\">"), std::string::npos);
}

TEST_F(ReportFixture, RendersInHeadlessChromiumWithoutConsoleErrors) {
  if (shell("command -v chromium").code != 0) GTEST_SKIP() << "chromium not installed (apt-get install chromium)";
  const fs::path html = dir() / "qs.html";
  // --dump-dom prints the DOM after load; console messages go to stderr with --enable-logging.
  const Result r = shell("timeout 120 chromium --headless --no-sandbox --disable-gpu --enable-logging=stderr --v=0 "
                         "--user-data-dir=" + (dir() / "chromium").string() + " --dump-dom file://" + html.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.find("CONSOLE"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("Uncaught"), std::string::npos) << r.out;
  // The parsed document holds the plots and their points.
  EXPECT_NE(r.out.find("<svg class=\"plot\""), std::string::npos);
  EXPECT_GT(count(r.out, "<circle"), 20);
  EXPECT_NE(r.out.find("<table id=\"ranking\">"), std::string::npos);
}

// The multi-fidelity quickstart (every point at "coarse", the best 3 again at the reference, about
// a second): its report compares the two levels on the promoted points, with the threshold given.
TEST(ReportCli, ScreenCampaignGetsSpeedAgainstErrorAtTheGivenThreshold) {
  const fs::path dir = fs::temp_directory_path() / ("demcal_report_screen_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::remove(dir / "mf.sqlite");
  const std::string exe = DEMCAL_EXE;
  const Result run = shell(exe + " run " + std::string(DEMCAL_SOURCE_DIR) + "/studies/multifidelity_quickstart.json --db " +
                           (dir / "mf.sqlite").string());
  ASSERT_EQ(run.code, 0) << run.out;
  const Result report = shell(exe + " report " + (dir / "mf.sqlite").string() + " --max-error 0.2 --html " +
                              (dir / "mf.html").string());
  ASSERT_EQ(report.code, 0) << report.out;
  const std::string html = read(dir / "mf.html");
  EXPECT_NE(html.find("<figure class=\"speed-error\">"), std::string::npos);
  EXPECT_NE(html.find("max error 20 %"), std::string::npos);
  // The study scores the tool's three forces: those are plotted and tabulated, the rest named.
  const size_t table = html.find("<table id=\"speed-error\">");
  ASSERT_NE(table, std::string::npos);
  const std::string t = html.substr(table, html.find("</table>", table) - table);
  EXPECT_NE(t.find("walls.tool.mean_force.x"), std::string::npos);
  EXPECT_EQ(t.find("particles.max_speed"), std::string::npos);
  EXPECT_EQ(count(html, "<figure class=\"speed-error\">"), 3);
  EXPECT_NE(html.find("measurements the study does not score also differ"), std::string::npos);
  // The responses: the coarse level's 10 points and the reference's 3, apart.
  EXPECT_NE(html.find("level 0 (reference): 3 point(s)"), std::string::npos);
  EXPECT_NE(html.find("level 1 (coarse): 10 point(s)"), std::string::npos);
  const Result bad = shell(exe + " report " + (dir / "mf.sqlite").string() + " --max-error five --html " +
                           (dir / "x.html").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("--max-error: expected a fraction >= 0 (0.05 is 5 %), got 'five'"), std::string::npos) << bad.out;
}

TEST_F(ReportFixture, BadArgumentsAreRefused) {
  const std::string exe = DEMCAL_EXE;
  Result r = shell(exe + " report " + (dir() / "qs.sqlite").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("usage: demcal report DB --html FILE"), std::string::npos) << r.out;
  r = shell(exe + " report " + (dir() / "missing.sqlite").string() + " --html " + (dir() / "x.html").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_FALSE(fs::exists(dir() / "missing.sqlite"));  // read-only: nothing created
}

}  // namespace
