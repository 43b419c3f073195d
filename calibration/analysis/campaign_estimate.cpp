#include "calibration/analysis/campaign_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "calibration/analysis/trial_schedule.hpp"
#include "calibration/campaign/stages_store.hpp"
#include "calibration/optimizers/optimizer.hpp"
#include "calibration/study/content_hash.hpp"
#include "calibration/study/plan.hpp"
#include "kernel/common/input_error.hpp"
#include "kernel/common/format.hpp"

namespace demcal::calibration {

namespace {

std::string models_key(const std::string& n, const std::string& t, const std::string& a, const std::string& r) {
  return n + " " + t + " " + a + " " + r;
}

std::string models_key(const ModelCombination& c) { return models_key(c.normal, c.tangential, c.adhesion, c.rolling); }

std::string num(double v, int digits = 3) { return format_significant(v, digits); }

// The smallest bed the thread efficiency was measured on (kTwoThreadEfficiencyLow) [spheres].
constexpr double kSmallestBenchBed = 10000.0;

// Which finished trials of the store a plan's trial may be: its stage, its models, its level.
using FinishedKey = std::tuple<std::string, std::string, int>;

// A trial of the plan before costs: the kind it is.
using Batch = std::vector<std::size_t>;
struct PlanChain {
  std::vector<Batch> batches;
};
struct PlanPhase {
  std::vector<PlanChain> chains;
  std::size_t at_once = 0;
};

// Builds the plan's phases kind by kind, taking each finished trial of the store off the plan once.
class PlanBuilder {
 public:
  PlanBuilder(const db::StoredCosts* stored, PlanRequest request) : request_(request) {
    if (!stored) return;
    for (const db::TrialCost& c : stored->trials)
      ++finished_[{c.stage, models_key(c.normal, c.tangential, c.adhesion, c.rolling), c.fidelity_level}];
    for (const db::EndedSearch& s : stored->ended_searches)
      ended_.insert({s.stage, models_key(s.normal, s.tangential, s.adhesion, s.rolling)});
  }

  std::size_t kind(const std::string& stage, const Study& study, int level) {
    for (std::size_t k = 0; k < kinds_.size(); ++k)
      if (kinds_[k].stage == stage && kinds_[k].fidelity_level == level) return k;
    TrialKind kind;
    kind.stage = stage;
    kind.fidelity_level = level;
    kind.tests = content_hash(written_tests(study));
    if (!stage.empty()) kind.label = "stage '" + stage + "'";
    if (study.fidelity) {
      if (!kind.label.empty()) kind.label += ", ";
      kind.label += "level ";
      kind.label += std::to_string(level);
      kind.label += " '" + study.fidelity->levels.at(std::size_t(level)).name + "'";
    }
    kinds_.push_back(kind);
    return kinds_.size() - 1;
  }

  // One planned trial of `kind` with `models` (empty: any models): false when a finished trial of the
  // store is it.
  bool plan_trial(std::size_t k, const std::string& models, bool at_most) {
    TrialKind& kind = kinds_[k];
    ++kind.planned;
    kind.at_most = kind.at_most || at_most;
    auto it = finished_.find({kind.stage, models, kind.fidelity_level});
    if (models.empty())
      it = std::find_if(finished_.begin(), finished_.end(), [&](const auto& f) {
        return std::get<0>(f.first) == kind.stage && std::get<2>(f.first) == kind.fidelity_level && f.second > 0;
      });
    if (it != finished_.end() && it->second > 0) {
      --it->second;
      ++kind.finished;
      return false;
    }
    ++kind.to_run;
    return true;
  }

  // A search that has ended plans what it ran, all of it finished: a rerun replays it.
  void ended_search(std::size_t k, const std::string& models) {
    TrialKind& kind = kinds_[k];
    const auto it = finished_.find({kind.stage, models, kind.fidelity_level});
    if (it == finished_.end()) return;
    kind.planned += it->second;
    kind.finished += it->second;
    it->second = 0;
  }

  // A design's trials in the order the runner claims them; with `per_combination`, one phase per
  // combination (a design stage with "from" whose combinations cannot run side by side: runs_combinations_side_by_side).
  void design(const std::string& stage, const Study& study, bool per_combination) {
    const Plan plan = plan_campaign(study);
    std::map<std::string, PlanPhase> by_combination;
    PlanPhase all;
    all.chains.resize(1);
    all.chains[0].batches.resize(1);
    std::vector<std::string> order;
    for (const PlannedTrial& t : plan.trials) {
      const PlannedPoint& p = plan.points[t.point];
      const std::size_t k = kind(stage, study, p.fidelity_level);
      if (!plan_trial(k, models_key(p.models), false)) continue;
      if (!per_combination) {
        all.chains[0].batches[0].push_back(k);
        continue;
      }
      PlanPhase& phase = by_combination[models_key(p.models)];
      if (phase.chains.empty()) {
        phase.chains.resize(1);
        phase.chains[0].batches.resize(1);
        order.push_back(models_key(p.models));
      }
      phase.chains[0].batches[0].push_back(k);
    }
    if (!per_combination) phases_.push_back(std::move(all));
    for (const std::string& m : order) phases_.push_back(std::move(by_combination[m]));
    if (study.fidelity && study.fidelity->mode == FidelityMode::screen) screen_promotion(stage, study, plan);
  }

  // A screen's best points again at level 0, once its coarse pass has ended.
  void screen_promotion(const std::string& stage, const Study& study, const Plan& screen) {
    const FidelitySpec& f = *study.fidelity;
    const std::size_t points = screen.points.size();
    const std::size_t promoted = f.promote_best ? std::min(points, std::size_t(*f.promote_best)) : points;
    // Passing every criterion is known only once the coarse pass ran: every point is the bound.
    const bool at_most = f.promote_passing;
    const std::size_t k = kind(stage, study, 0);
    PlanPhase phase;
    phase.chains.resize(1);
    phase.chains[0].batches.resize(1);
    for (std::size_t i = 0; i < promoted; ++i)
      for (int r = 0; r < study.replicates; ++r)
        // Which points get promoted is not known: a finished level-0 trial of any of them counts.
        if (plan_trial(k, std::string(), at_most))
          phase.chains[0].batches[0].push_back(k);
    phases_.push_back(std::move(phase));
    notes_.push_back((stage.empty() ? std::string() : "stage '" + stage + "': ") + "the " + std::string(at_most ? "promoted points (at most every point: those passing every "
                                                    "criterion)" : "best " + std::to_string(promoted) + " point(s)") +
                     " run again at level 0 after the coarse pass");
  }

  // An optimiser per combination: at most max_evaluations points of `replicates` trials each, asked
  // for a batch at a time; stored trials are replayed, not run.
  void optimizer(const std::string& stage, const Study& study) {
    const OptimizerSpec& o = *study.optimizer;
    const int dims = int(study.range_parameters().size());
    const int per_batch = study.replicates * (uses_gradient(o.method) ? 2 * dims + 1 : 1);
    const std::size_t k = kind(stage, study, 0);
    PlanPhase phase;
    phase.at_once = std::size_t(std::max(1, (request_.workers + per_batch - 1) / per_batch));
    for (const ModelCombination& c : study.combinations) {
      PlanChain chain;
      if (ended_.count({stage, models_key(c)})) {
        ended_search(k, models_key(c));
        continue;
      }
      for (std::int64_t i = 0; i < std::int64_t(o.max_evaluations) * study.replicates; ++i) {
        if (!plan_trial(k, models_key(c), true)) continue;
        if (chain.batches.empty() || int(chain.batches.back().size()) == per_batch) chain.batches.emplace_back();
        chain.batches.back().push_back(k);
      }
      phase.chains.push_back(std::move(chain));
    }
    phases_.push_back(std::move(phase));
    notes_.push_back((stage.empty() ? std::string() : "stage '" + stage + "': ") + o.method + " asks for " + std::to_string(per_batch) + " trial(s) at a time (" +
                     (uses_gradient(o.method) ? "a point and its " + std::to_string(2 * dims) + " difference points, x " : "") +
                     std::to_string(study.replicates) + " replicate(s)) and waits for them; " +
                     std::to_string(std::min(phase.at_once, study.combinations.size())) + " combination(s) search at once");
  }

  void study(const std::string& stage, const Study& s, bool per_combination) {
    if (s.optimizer)
      optimizer(stage, s);
    else
      design(stage, s, per_combination);
    if (s.budget.max_trials || s.budget.max_hours || s.budget.stop_at_minute)
      notes_.push_back((stage.empty() ? std::string("the study's") : "stage '" + stage + "''s") +
                       " budget may stop the campaign sooner (it is not counted here)");
  }

  std::vector<TrialKind>& kinds() { return kinds_; }
  const std::vector<PlanPhase>& phases() const { return phases_; }
  std::vector<std::string>& notes() { return notes_; }

 private:
  PlanRequest request_;
  std::map<FinishedKey, std::int64_t> finished_;
  std::set<std::pair<std::string, std::string>> ended_;  // stage, models
  std::vector<TrialKind> kinds_;
  std::vector<PlanPhase> phases_;
  std::vector<std::string> notes_;
};

// The measured cost of each kind, from the finished trials of its stage and level.
void measure(std::vector<TrialKind>& kinds, const std::vector<db::TrialCost>& stored) {
  for (TrialKind& k : kinds) {
    double cpu = 0, cpu_timed = 0, wall_timed = 0, particles = 0, steps = 0, particle_steps = 0, cpu_of_steps = 0;
    for (const db::TrialCost& c : stored) {
      if (c.stage != k.stage || c.fidelity_level != k.fidelity_level) continue;
      if (c.status != db::TrialStatus::complete) ++k.not_complete;
      const double seconds = c.cpu_seconds.value_or(c.wall_seconds);
      k.min_cpu_seconds = k.measured == 0 ? seconds : std::min(k.min_cpu_seconds, seconds);
      k.max_cpu_seconds = k.measured == 0 ? seconds : std::max(k.max_cpu_seconds, seconds);
      ++k.measured;
      cpu += seconds;
      particles += double(c.particles);
      steps += double(c.steps);
      if (c.cpu_seconds) {
        cpu_timed += *c.cpu_seconds;
        wall_timed += c.wall_seconds;
      } else {
        ++k.from_wall;
      }
      if (c.particle_steps) {
        particle_steps += double(*c.particle_steps);
        cpu_of_steps += seconds;
      }
    }
    if (k.measured == 0) continue;
    k.mean_cpu_seconds = cpu / double(k.measured);
    k.mean_particles = particles / double(k.measured);
    k.mean_steps = steps / double(k.measured);
    if (wall_timed > 0) k.cpu_per_wall = cpu_timed / wall_timed;
    if (cpu_of_steps > 0 && particle_steps > 0) k.particle_steps_per_cpu_second = particle_steps / cpu_of_steps;
  }
  for (TrialKind& k : kinds) {
    if (k.measured > 0) continue;
    const auto same = std::find_if(kinds.begin(), kinds.end(), [&](const TrialKind& o) {
      return o.measured > 0 && o.tests == k.tests && o.fidelity_level == k.fidelity_level;
    });
    if (same == kinds.end()) continue;
    k.costed_as = same->label;
    k.mean_cpu_seconds = same->mean_cpu_seconds;
    k.min_cpu_seconds = same->min_cpu_seconds;
    k.max_cpu_seconds = same->max_cpu_seconds;
    k.cpu_per_wall = same->cpu_per_wall;
    k.mean_particles = same->mean_particles;
    k.mean_steps = same->mean_steps;
    k.particle_steps_per_cpu_second = same->particle_steps_per_cpu_second;
  }
}

// The assumptions every estimate states, before the plan's own.
std::vector<std::string> rule_notes(const CampaignEstimate& e) {
  std::vector<std::string> out;
  std::int64_t from_wall = 0;
  double busiest = 0;
  for (const TrialKind& k : e.kinds) {
    from_wall += k.from_wall;
    if (k.cpu_per_wall) busiest = std::max(busiest, *k.cpu_per_wall);
  }
  std::int64_t not_complete = 0;
  for (const TrialKind& k : e.kinds) not_complete += k.not_complete;
  std::string cost = "a planned trial costs the mean CPU seconds of the finished trials of its kind in the store";
  if (not_complete > 0)
    cost += " (" + std::to_string(not_complete) + " of them failed or unstable: planned trials will end in the same ways)";
  if (from_wall > 0)
    cost += "; " + std::to_string(from_wall) + " of them have no CPU time (trials ran side by side) and count their wall "
            "seconds, right when each ran on one thread";
  out.push_back(cost);
  // Stored CPU time of a run on several threads holds their waiting: read as one thread's work it is too much.
  if (busiest > 1.2)
    out.push_back("the stored trials used up to " + num(busiest) + " CPU s per wall s (several threads): their CPU "
                  "seconds hold those threads' waiting, so this estimate errs long");
  const int t = e.request.threads;
  if (t == 1) {
    out.push_back("one thread: a trial takes its CPU seconds");
  } else {
    std::string threads = "on " + std::to_string(t) + " threads a trial of C CPU seconds takes C / (" + std::to_string(t) +
                          " x e), e = " + num(kTwoThreadEfficiencyLow) + " to " + num(kTwoThreadEfficiencyHigh) +
                          " (two threads against one, `demcal bench` on 10k to 200k spheres: docs/performance.md, "
                          "\"Threads and jobs\")";
    if (t > 2) threads += "; not measured beyond two threads, the same range is assumed (it may be lower)";
    out.push_back(threads);
    // The efficiency falls with the bed's size (0.64 at 10k against 0.85 at 200k): a smaller scene is
    // outside what was measured, on the side that scales worse.
    double fewest = kSmallestBenchBed;
    for (const TrialKind& k : e.kinds)
      if (k.to_run > 0 && k.costed()) fewest = std::min(fewest, k.mean_particles);
    if (fewest < kSmallestBenchBed)
      out.push_back("trials of " + std::to_string(std::llround(fewest)) + " particles are smaller than the 10 000-sphere "
                    "bed of the lowest e: threads may gain less than assumed");
  }
  return out;
}

CampaignEstimate finish(PlanBuilder& b, const db::StoredCosts* stored, PlanRequest request, bool several_phases) {
  CampaignEstimate e;
  e.request = request;
  e.with_store = stored != nullptr;
  e.kinds = b.kinds();
  for (const TrialKind& k : e.kinds) {
    e.planned += k.planned;
    e.finished += k.finished;
    e.to_run += k.to_run;
    e.at_most = e.at_most || k.at_most;
  }
  if (!stored) {
    e.why = "it cannot be estimated without a store: the scenes size their beds as they build them and run until "
            "their measurements settle (a steady window, a heap at rest), so neither the particles nor the steps of "
            "a trial are known before it runs; run a few trials first (demcal run STUDY.json --db STORE, stopped "
            "with Ctrl-C or by a \"budget\": {\"max_trials\": N}) and pass --db STORE";
    return e;
  }
  measure(e.kinds, stored->trials);
  for (const TrialKind& k : e.kinds)
    if (k.to_run > 0 && !k.costed()) {
      e.why = "the store has no finished trial" + (k.label.empty() ? std::string() : " of " + k.label) +
              " yet to measure its cost: run one first";
      return e;
    }
  e.notes = rule_notes(e);
  for (const TrialKind& k : e.kinds)
    if (k.to_run > 0 && k.measured == 0)
      e.notes.push_back(k.label + " has no finished trial of its own: costed as the trials of " + k.costed_as +
                        ", which run the same tests (at other parameter values, which move a trial's cost too)");
  for (const std::string& n : b.notes()) e.notes.push_back(n);

  std::vector<SchedulePhase> phases;
  for (const PlanPhase& p : b.phases()) {
    SchedulePhase s;
    s.at_once = p.at_once;
    for (const PlanChain& c : p.chains) {
      ScheduleChain chain;
      for (const Batch& batch : c.batches) {
        chain.batches.emplace_back();
        for (std::size_t k : batch) chain.batches.back().push_back(e.kinds[k].mean_cpu_seconds / request.threads);
      }
      s.chains.push_back(std::move(chain));
    }
    phases.push_back(std::move(s));
  }
  // Every cost scales by the same 1 / e, and so does the schedule's length.
  const double perfect = wall_seconds(phases, request.workers);
  const bool one = request.threads == 1;
  e.wall_low_seconds = perfect / (one ? 1.0 : kTwoThreadEfficiencyHigh);
  e.wall_high_seconds = perfect / (one ? 1.0 : kTwoThreadEfficiencyLow);
  std::string workers = "trials go to the next free worker in the order the runner claims them (lowest id first)";
  if (e.kinds.size() == 1 && !e.at_most && !several_phases && e.to_run > 0)
    workers += ": " + std::to_string(e.to_run) + " trial(s) of equal cost on " + std::to_string(request.workers) +
               " worker(s) take " + std::to_string((e.to_run + request.workers - 1) / request.workers) + " round(s)";
  e.notes.push_back(workers);
  return e;
}

}  // namespace

void check_store_of_study(const std::string& path, const std::vector<db::StoredStudy>& stored, const Study& study) {
  for (const db::StoredStudy& s : stored)
    if (s.hash != study.hash)
      throw InputError(path + ": holds the results of another study ('" + s.name +
                       "', or an earlier version of this one); expected the results of '" + study.name +
                       "' (study hash " + study.hash + ")");
}

void check_store_of_staged_study(const std::string& path, const std::vector<db::StoredStudy>& stored,
                                 const StagedStudy& staged) {
  if (const auto conflict = stages_store_conflict(stored, staged))
    throw InputError(path + ": holds the results of " + *conflict + "; expected the stages of '" + staged.name +
                     "' (staged study hash " + staged.hash + ")");
}

CampaignEstimate estimate_campaign(const Study& study, const db::StoredCosts* stored, PlanRequest request) {
  PlanBuilder b(stored, request);
  b.study("", study, false);
  const bool screen = study.fidelity && study.fidelity->mode == FidelityMode::screen;
  return finish(b, stored, request, screen);
}

CampaignEstimate estimate_staged_campaign(const StagedStudy& staged, const db::StoredCosts* stored,
                                          PlanRequest request) {
  PlanBuilder b(stored, request);
  bool from_skips = false;
  for (const StageSpec& s : staged.stages) {
    // A stage with "from" runs one study per combination, each with the values its combination took;
    // their plans have the size and the order of the stage as checked.
    b.study(s.name, s.checked, !s.from.empty() && !runs_combinations_side_by_side(s.checked));
    from_skips = from_skips || !s.from.empty();
  }
  b.notes().push_back("stages run one after the other");
  if (from_skips)
    b.notes().push_back("a stage with \"from\" skips a combination its earlier stage has no complete point of: its "
                        "trials are counted here");
  return finish(b, stored, request, true);
}

}  // namespace demcal::calibration
