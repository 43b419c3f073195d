#include <algorithm>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>

#include <unistd.h>

#include "app/build_info.hpp"
#include "app/commands.hpp"
#include "app/flag_values.hpp"
#include "app/parallel_launch.hpp"
#ifdef DEMCAL_WITH_MPI
#include "app/mpi_run.hpp"
#endif
#include "calibration/campaign/campaign.hpp"
#include "calibration/campaign/staged_campaign.hpp"
#include "calibration/campaign/trial_pool.hpp"
#include "calibration/study/stages.hpp"
#include "calibration/study/study.hpp"
#include "db/run_lock.hpp"
#include "db/store.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/json/json_reader.hpp"

namespace demcal::app {

namespace {

std::atomic<bool> g_stop{false};

// First signal: stop claiming, let running trials finish and be stored. Second: leave at once;
// trials still running are reset to pending by the next start.
extern "C" void on_signal(int) {
  if (g_stop.exchange(true)) _exit(130);
  const char msg[] = "\ndemcal run: stopping after the running trials (signal again to leave them to the next run)\n";
  const ssize_t ignored = write(2, msg, sizeof msg - 1);
  (void)ignored;
}

}  // namespace

int run(const Args& args) {
  const ParallelLaunch launch = parallel_launch();
  if (const std::string why = refuse_srun_without_mpi(launch); !why.empty()) throw InputError(why);
#ifdef DEMCAL_WITH_MPI
  if (launch.launched) return run_mpi(args);
#else
  if (const std::string why = refuse_without_mpi(launch); !why.empty()) throw InputError(why);
#endif
  return run_study(args, nullptr);
}

int run_study(const Args& args, calibration::RemoteWorkers* workers) {
  std::string file, db_path;
  int jobs = 0;
  bool allow_version_change = false;
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (args[k] == "--db" && k + 1 < args.size())
      db_path = args[++k];
    else if (args[k] == "--jobs")
      jobs = positive_flag(args, k, "--jobs");
    else if (args[k] == "--allow-version-change")
      allow_version_change = true;
    else if (file.empty() && !args[k].starts_with("--"))
      file = args[k];
    else
      throw InputError("usage: demcal run STUDY.json [--db FILE] [--jobs N] [--allow-version-change]; unexpected '" + args[k] + "'");
  }
  if (file.empty()) throw InputError("usage: demcal run STUDY.json [--db FILE] [--jobs N] [--allow-version-change]");
  const nlohmann::json root = JsonReader::parse_file(file);
  const bool staged = calibration::is_staged_study(root);
  const calibration::StagedStudy stages = staged ? calibration::read_staged_study(root, file) : calibration::StagedStudy{};
  const calibration::Study study = staged ? calibration::Study{} : calibration::read_study(root, file);
  for (const auto& skipped : study.skipped_combinations) std::cerr << "demcal run: skipped " << skipped << '\n';
  if (db_path.empty()) db_path = std::filesystem::path(file).stem().string() + ".sqlite";
  // Held until the ranking is printed: a second run on this store is refused meanwhile.
  const db::RunLock lock(db_path);

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  calibration::CampaignOptions opt;
  opt.db_path = db_path;
  opt.jobs = jobs;
  opt.stop = &g_stop;
  opt.log = &std::cerr;
  opt.progress_bar = isatty(STDERR_FILENO) != 0;  // a log file or a test gets plain lines
  opt.build = {build::version(), build::commit(), build::results_key()};
  opt.allow_version_change = allow_version_change;
  opt.workers = workers;
  calibration::CampaignReport report;
  std::vector<std::int64_t> last_stage;
  if (staged) {
    calibration::StagedReport r = calibration::run_staged_campaign(stages, opt);
    report = r.campaign;
    last_stage = r.last_studies;
  } else {
    report = calibration::run_campaign(study, opt);
  }
  std::cerr << "demcal run: " << report.message << '\n';
  const db::Store store = db::Store::open(db_path, db::OpenMode::read_only);
  if (staged) {
    std::cerr << "demcal run: the ranking of the last stage that ran (every stage: sqlite3 " << db_path
              << " 'select * from stage_ranking')\n";
    print_ranking_table(std::cout, store.ranking_of_studies(last_stage, stages.ranking_top));
  } else {
    print_ranking_table(std::cout, store.ranking(study.ranking_top));
  }
  if (report.end == calibration::CampaignEnd::interrupted) return 130;
  return 0;
}

}  // namespace demcal::app
