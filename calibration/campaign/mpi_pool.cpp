#include "calibration/campaign/mpi_pool.hpp"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <exception>
#include <map>
#include <optional>
#include <thread>
#include <vector>

#include "calibration/campaign/trial_process.hpp"
#include "calibration/campaign/trial_wire.hpp"

namespace demcal::calibration {

using nlohmann::json;

namespace {

// Rank 0 to a worker: a trial; a worker to rank 0: its outcome, or how its process died; rank 0
// to a worker: leave.
constexpr int kTrialTag = 1;
constexpr int kOutcomeTag = 2;
constexpr int kStopTag = 3;

// How long a side that found nothing to do sleeps before it looks again. A blocking MPI receive
// would spin on a core (Open MPI's default), which the trials need.
constexpr auto kIdlePoll = std::chrono::microseconds(500);

void send_text(const std::string& text, int rank, int tag) {
  MPI_Send(text.data(), int(text.size()), MPI_CHAR, rank, tag, MPI_COMM_WORLD);
}

std::string receive_text(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_CHAR, &n);
  std::string text(std::size_t(n), '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

std::string trial_text(const TrialTask& t) {
  return "trial " + std::to_string(t.trial.id) + " (point " + std::to_string(t.trial.point_id) + " rep " +
         std::to_string(t.trial.replicate) + ")";
}

// A trial out on a worker, or waiting to go out again after its process died.
struct Handed {
  TrialTask task;
  int runs = 0;             // processes started for it so far
  std::string first_death;  // how the first one died
  int died_on = 0;          // the rank it died on (0: none)
};

class MpiPool : public TrialPool {
 public:
  MpiPool(const Study& study, int threads, int size, std::ostream* log)
      : study_(study), threads_(threads), size_(size), log_(log), thread_([this] { dispatch(); }) {}
  ~MpiPool() override {
    tasks.close();
    closing_ = true;
    thread_.join();
  }
  MpiPool(const MpiPool&) = delete;
  MpiPool& operator=(const MpiPool&) = delete;

 private:
  void hand_out(Handed h, int rank, std::map<int, Handed>& busy) {
    const Study& study = h.task.study ? *h.task.study : study_;
    const json message = {{"task", h.task.trial.id},
                          {"label", std::to_string(h.task.trial.id)},
                          {"request", request_to_json(trial_request(study, h.task.point, threads_, h.task.trial.seed))}};
    send_text(message.dump(), rank, kTrialTag);
    ++h.runs;
    busy.emplace(rank, std::move(h));
  }

  // A finished run: its outcome to the writer, or the trial back in line (once) when its process died.
  void take_back(int rank, const std::string& text, std::map<int, Handed>& busy, std::deque<Handed>& again) {
    Handed h = std::move(busy.at(rank));
    busy.erase(rank);
    TrialOutcome outcome;
    std::string death;
    try {
      const json j = json::parse(text);
      if (j.contains("died")) death = j["died"].get<std::string>();
      else outcome = outcome_from_json(j.at("outcome"));
    } catch (const std::exception& e) {
      death = std::string("rank ") + std::to_string(rank) + " sent an unreadable answer: " + e.what();
    }
    if (death.empty()) return done.push({std::move(h.task), std::move(outcome)});
    const bool last = h.runs >= kTrialProcessRuns;
    if (log_)
      *log_ << ("demcal run: " + trial_text(h.task) + ": its process on rank " + std::to_string(rank) + " died (" + death +
                (last ? "); stored failed\n" : "); it runs again\n"));
    if (last) return done.push({std::move(h.task), died_every_time(h.first_death, death)});
    h.first_death = death;
    h.died_on = rank;
    again.push_back(std::move(h));
  }

  void dispatch() {
    std::vector<int> idle;
    for (int r = size_ - 1; r >= 1; --r) idle.push_back(r);  // rank 1 first
    std::map<int, Handed> busy;
    std::deque<Handed> again;
    for (;;) {
      // Read first: once it is set, a queue found empty below is empty for good.
      const bool closing = closing_.load();
      bool worked = false, queue_empty = false;
      while (!idle.empty()) {
        // A trial run again goes to a rank other than the one it died on, when one is idle.
        auto retry = again.end();
        std::size_t slot = idle.size() - 1;
        for (auto it = again.begin(); it != again.end() && retry == again.end(); ++it)
          for (std::size_t k = idle.size(); k-- > 0;)
            if (idle[k] != it->died_on || size_ == 2) {
              retry = it;
              slot = k;
              break;
            }
        if (retry == again.end() && !again.empty() && busy.empty()) retry = again.begin();  // only its old rank is left
        std::optional<Handed> next;
        if (retry != again.end()) {
          next = std::move(*retry);
          again.erase(retry);
        } else if (auto t = tasks.pop_for(std::chrono::milliseconds(0))) {
          next.emplace();
          next->task = std::move(*t);
        } else {
          queue_empty = true;
          break;
        }
        const int rank = idle[slot];
        idle.erase(idle.begin() + std::ptrdiff_t(slot));
        hand_out(std::move(*next), rank, busy);
        worked = true;
      }
      int arrived = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, kOutcomeTag, MPI_COMM_WORLD, &arrived, &status);
      if (arrived) {
        const std::string text = receive_text(status);
        take_back(status.MPI_SOURCE, text, busy, again);
        idle.push_back(status.MPI_SOURCE);
        worked = true;
      }
      if (worked) continue;
      if (closing && queue_empty && busy.empty() && again.empty()) return;
      std::this_thread::sleep_for(kIdlePoll);
    }
  }

  const Study& study_;
  int threads_;
  int size_;
  std::ostream* log_;
  std::atomic<bool> closing_{false};
  std::thread thread_;  // last: it starts once everything above is set
};

}  // namespace

std::string MpiWorkers::describe() const { return std::to_string(size_ - 1) + " MPI worker rank(s)"; }

std::unique_ptr<TrialPool> MpiWorkers::start(const Study& study, int threads) {
  return std::make_unique<MpiPool>(study, threads, size_, log_);
}

void MpiWorkers::release() {
  for (int r = 1; r < size_; ++r) send_text({}, r, kStopTag);
}

void serve_trials(const std::string& exe) {
  for (;;) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
    if (!arrived) {
      std::this_thread::sleep_for(kIdlePoll);
      continue;
    }
    const std::string text = receive_text(status);
    if (status.MPI_TAG == kStopTag) return;
    json answer;
    try {
      const json message = json::parse(text);
      answer["task"] = message.at("task");
      const ProcessRun run = run_trial_process(exe, message.at("request").dump(), message.at("label").get<std::string>());
      if (run.outcome) answer["outcome"] = outcome_to_json(*run.outcome);
      else answer["died"] = run.death;
    } catch (const std::exception& e) {
      answer["died"] = std::string("the worker could not read the trial: ") + e.what();
    }
    send_text(answer.dump(), 0, kOutcomeTag);
  }
}

}  // namespace demcal::calibration
