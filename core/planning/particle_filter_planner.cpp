// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/particle_filter_planner.h"

#include <algorithm>
#include <limits>
#include <atomic>
#include <mutex>
#include <numeric>
#include <set>
#include <utility>

#include "mission/seeded_random.h"
#include "parallel/worker_pool.h"
#include "planning/search_context.h"
#include "planning/unvisited_candidates.h"

namespace pdm {
namespace {

using Options = ParticleFilterPlanner::Options;

// No weight may be <= 0: normalisation must not divide by zero, and a particle whose rollouts all fail keeps
// a (tiny) chance instead of a negative one.
constexpr double kMinWeight = 1e-9;
constexpr std::size_t kNever = static_cast<std::size_t>(-1);
constexpr std::uint64_t kResamplerStream = ~std::uint64_t{0};
constexpr std::uint64_t kSampleStream = 0x5A4D504C45ull << 24;  // the stochastic mode's sample choices

// One independent stream per (seed, iteration, particle), so a particle's draws do not depend on which thread
// rolls it out; SeededRandom draws the same numbers with every standard library. Nested hashing keeps the
// streams of neighbouring (iteration, particle) pairs unrelated.
SeededRandom streamFor(std::uint64_t seed, std::uint64_t iteration, std::uint64_t stream) {
  auto hash = [](std::uint64_t x) { return SeededRandom(x).next(); };
  return SeededRandom(hash(hash(hash(seed) ^ iteration) ^ stream));
}

// Fisher-Yates.
void shuffle(std::vector<int>& v, SeededRandom& rng) {
  for (std::size_t i = v.size(); i > 1; --i)
    std::swap(v[i - 1], v[static_cast<std::size_t>(rng.uniformInt(0, static_cast<long>(i) - 1))]);
}

// One particle's pass of an iteration (Algorithm 2, lines 7-17).
struct Rollout {
  // P_k + tau[1..l] + home (then + each rally point) for l = 0, 1, ...
  std::vector<std::pair<std::vector<int>, Evaluation>> tests;
  double weight = kMinWeight;
  bool extend = false;  // P_k grows by `first`
  int first = 0;        // tau[1]
};

class Run {
 public:
  Run(SearchContext& ctx, std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
      const Options& options)
      : ctx_(ctx),
        problem_(std::move(problem)),
        stop_(stop),
        options_(options),
        candidates_(problem_->candidates),
        particles_(static_cast<std::size_t>(std::max(1, options.particles))),
        workers_(std::clamp(options.threads, 1, static_cast<int>(particles_))),
        theta_reward_(options.theta_reward.value_or(problem_->scenario.objective.reward)),
        theta_health_(options.theta_health.value_or(problem_->scenario.objective.health_cost)),
        theta_energy_(options.theta_energy.value_or(problem_->scenario.objective.energy_cost)),
        // With one worker the paths are offered as they are found, in particle order, so the anytime history
        // carries the exact call counts; with several they are offered in that same order after each pass.
        offer_inline_(options.result == ParticleFilterPlanner::Result::BestSeen && workers_ == 1),
        offer_after_(options.result == ParticleFilterPlanner::Result::BestSeen && workers_ > 1),
        sample_count_(problem_->chance ? problem_->chance->samples.size() : 0) {}

  // Returns the number of iterations completed.
  long run() {
    // D = N in the deterministic mode; the stochastic mode lets D > N (Section 7) so that promising
    // particles are not ruled out by one unlucky sample: D = 2N there.
    const long n = std::max<long>(1, static_cast<long>(candidates_.size()));
    const long depth = options_.iterations > 0 ? options_.iterations : (sample_count_ > 0 ? 2 * n : n);
    std::vector<std::vector<int>> prefixes(particles_);  // P_k = (): the route so far, after the start state
    std::vector<Rollout> rollouts(particles_);
    std::vector<double> weights(particles_);
    long done = 0;
    while (done < depth && !ctx_.shouldStop()) {
      rollAll(done, prefixes, rollouts);
      if (offer_after_)
        for (const Rollout& r : rollouts)
          for (const auto& [path, e] : r.tests) offer(path, e);
      for (std::size_t k = 0; k < particles_; ++k) {
        weights[k] = rollouts[k].weight;
        if (rollouts[k].extend) prefixes[k].push_back(rollouts[k].first);
      }
      const auto j =
          static_cast<std::size_t>(std::max_element(weights.begin(), weights.end()) - weights.begin());
      if (options_.result == ParticleFilterPlanner::Result::Literal) record(prefixes[j], rollouts[j]);
      // A cut-short pass is offered and recorded, not resampled. ctx_ is asked first so that it latches the
      // stop (the status) even when a worker saw the budget run out before the last calls were counted.
      if (ctx_.shouldStop() || stopping_) break;
      prefixes = resampled(prefixes, weights, done);
      ++done;
      ctx_.reportProgress(done, static_cast<double>(done) / static_cast<double>(depth), true);
    }
    if (recorded_) offer(recorded_->first, recorded_->second);
    return done;
  }

  [[nodiscard]] long reflownLegs() const { return reflown_legs_; }
  [[nodiscard]] long reflownSteps() const { return reflown_steps_; }

 private:
  void rollAll(long iteration, const std::vector<std::vector<int>>& prefixes, std::vector<Rollout>& out) {
    // Each particle's rollout writes only its own slot, so the pool's scheduling never changes the result.
    pool_.parallelFor(particles_, [&](std::size_t k) {
      try {
        out[k] = rollout(prefixes[k], iteration, k);
      } catch (...) {
        std::lock_guard gate(gate_mutex_);
        stopping_ = true;
        throw;
      }
    });
  }

  Rollout rollout(const std::vector<int>& prefix, long iteration, std::size_t k) {
    SeededRandom rng = streamFor(options_.seed, static_cast<std::uint64_t>(iteration), k);
    std::vector<int> tau = unvisitedCandidates(candidates_, prefix);
    shuffle(tau, rng);

    Rollout out;
    std::optional<double> last;
    std::size_t l_fail = kNever;
    bool complete = true;
    std::vector<int> body = prefix;
    // l runs to |tau| at most: the printed loop has no guard once tau runs out.
    for (std::size_t l = 0; l <= tau.size() && complete; ++l) {
      if (l > 0) body.push_back(tau[l - 1]);
      // The test path body + home; where the scenario has rally points, body + each of them too, the best
      // one standing for the step (one call each).
      std::optional<Evaluation> step;
      std::vector<int> test = body;
      test.push_back(0);
      for (int end : problem_->terminals) {
        if (!beginCall()) {
          complete = false;
          break;
        }
        test.back() = end;
        const Evaluation e =
            sample_count_ > 0 ? ctx_.evaluateSample(sampleFor(iteration, k), test) : simulate(test);
        if (offer_inline_) offer(test, e);
        out.tests.emplace_back(test, e);
        if (!step || SearchContext::betterCompletion(e, *step)) step = e;
      }
      if (!step || !complete) break;
      // PF2: literally w_k is overwritten on every pass, so it would end as the failed path's score.
      if (step->feasible || options_.weight == ParticleFilterPlanner::Weight::Literal) last = score(*step);
      if (!step->feasible) {
        l_fail = l;
        break;
      }
    }
    out.weight = std::max(kMinWeight, last.value_or(kMinWeight));
    // PF1: 'unless failure is likely for even the shortest extension' -- P_k + tau[1] + home failed.
    const bool extend_rule = options_.extend == ParticleFilterPlanner::Extend::Always || l_fail >= 2;
    out.extend = complete && !tau.empty() && extend_rule;
    out.first = tau.empty() ? 0 : tau.front();
    return out;
  }

  // The paper's stochastic mode: each particle's pass is simulated on one drawn sample (its own stream, so
  // the deterministic mode's draws are untouched).
  std::size_t sampleFor(long iteration, std::size_t k) const {
    SeededRandom rng = streamFor(options_.seed, static_cast<std::uint64_t>(iteration), kSampleStream ^ k);
    return static_cast<std::size_t>(rng.uniformInt(0, static_cast<long>(sample_count_) - 1));
  }

  // A route offered as a solution must meet the chance constraint on every sample, not only on the one
  // its pass was simulated on: such a route is evaluated on all of them first (one more call).
  void offer(const std::vector<int>& path, const Evaluation& e) {
    if (sample_count_ == 0) {
      ctx_.offer(path, e);
      return;
    }
    if (!e.feasible || !ctx_.mayImprove(e.reward, std::numeric_limits<double>::infinity())) return;
    if (!beginCall()) return;
    ctx_.offer(path, ctx_.evaluateOnly(path));
  }

  [[nodiscard]] double score(const Evaluation& e) const {
    return theta_reward_ * e.reward - theta_health_ * e.health_cost - theta_energy_ * e.energy_cost;
  }

  // Reserves the next simulator call or says the run must stop. Every call of the run is reserved here
  // first, so projecting the budget on the reservations keeps it exact with several workers (the evaluator's
  // own count lags the calls still in flight). While workers run, ctx_ is only touched under this lock.
  bool beginCall() {
    std::lock_guard lock(gate_mutex_);
    if (stopping_) return false;
    EvaluationCounters projected = ctx_.evaluator().counters();
    projected.calls = std::max(projected.calls, reserved_calls_);
    if (ctx_.shouldStop() || stop_.shouldStop(projected)) {
      stopping_ = true;
      return false;
    }
    ++reserved_calls_;
    return true;
  }

  Evaluation simulate(const std::vector<int>& path) {
    Evaluation e = ctx_.evaluateOnly(path);
    if (!options_.memoize && !firstRequest(path)) flyAgain(path);
    return e;
  }
  bool firstRequest(const std::vector<int>& path) {
    std::lock_guard lock(seen_mutex_);
    return seen_.insert(path).second;
  }
  // Without the memo a repeat costs what the paper's simulator paid: the whole path from the start state.
  void flyAgain(const std::vector<int>& path) {
    RouteEvaluator cold(problem_);
    cold.evaluate(path);
    const EvaluationCounters c = cold.counters();
    reflown_legs_ += c.legs;
    reflown_steps_ += c.integrator_steps;
  }

  // PF3 literal: the highest-weight particle's prefix + home, stored after each pass for interruptibility.
  // Usually one of its own test paths; a route that does not get home is not kept.
  void record(const std::vector<int>& prefix, const Rollout& r) {
    std::vector<int> route = prefix;
    route.push_back(problem_->home_id);
    for (const auto& [path, e] : r.tests) {
      if (path != route) continue;
      if (e.feasible) recorded_.emplace(route, e);
      return;
    }
    if (!beginCall()) return;
    const Evaluation e = simulate(route);
    if (e.feasible) recorded_.emplace(route, e);
  }

  // PF4, on the normalised weights w / sum(w).
  std::vector<std::vector<int>> resampled(const std::vector<std::vector<int>>& prefixes,
                                          const std::vector<double>& weights, long iteration) const {
    SeededRandom rng = streamFor(options_.seed, static_cast<std::uint64_t>(iteration), kResamplerStream);
    const std::size_t n = weights.size();
    std::vector<double> cdf(n);
    std::partial_sum(weights.begin(), weights.end(), cdf.begin());
    const double total = cdf.back();
    for (double& c : cdf) c /= total;
    cdf.back() = 1.0;
    std::vector<std::vector<int>> out(n);
    if (options_.resample == ParticleFilterPlanner::Resample::Systematic) {
      // One draw, n evenly spaced pointers: lower variance than n independent draws.
      const double u0 = rng.uniform01() / static_cast<double>(n);
      std::size_t i = 0;
      for (std::size_t m = 0; m < n; ++m) {
        const double u = u0 + static_cast<double>(m) / static_cast<double>(n);
        while (i + 1 < n && cdf[i] <= u) ++i;
        out[m] = prefixes[i];
      }
    } else {
      for (std::size_t m = 0; m < n; ++m) {
        const auto i =
            static_cast<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), rng.uniform01()) - cdf.begin());
        out[m] = prefixes[std::min(i, n - 1)];
      }
    }
    return out;
  }

  SearchContext& ctx_;
  std::shared_ptr<const ReplanningProblem> problem_;
  const StopCondition& stop_;
  const Options& options_;
  const std::vector<int>& candidates_;
  std::size_t particles_;
  int workers_;
  double theta_reward_, theta_health_, theta_energy_;
  bool offer_inline_, offer_after_;
  std::size_t sample_count_;  // samples of the chance constraint (0: deterministic)

  std::mutex gate_mutex_;
  bool stopping_ = false;  // guarded by gate_mutex_ while workers run
  long reserved_calls_ = 0;
  std::mutex seen_mutex_;
  std::set<std::vector<int>> seen_;
  std::atomic<long> reflown_legs_{0}, reflown_steps_{0};
  WorkerPool pool_{workers_};
  std::optional<std::pair<std::vector<int>, Evaluation>> recorded_;
};

}  // namespace

PlanResult ParticleFilterPlanner::solve(std::shared_ptr<const ReplanningProblem> problem,
                                        const StopCondition& stop, ProgressSink* progress) {
  SearchContext ctx(problem, stop, progress, name(), TieRule::FirstFound);  // Algorithm 2's rule
  Run run(ctx, std::move(problem), stop, options_);
  const long iterations = run.run();
  // A sampler never proves optimality.
  PlanResult r = ctx.finish(false, iterations);
  r.counters.legs += run.reflownLegs();
  r.counters.integrator_steps += run.reflownSteps();
  return r;
}

ParticleFilterPlanner::Options ParticleFilterPlanner::optionsFrom(const PlannerParams& p) {
  Options o;
  o.particles = static_cast<int>(p.getInt("particles"));
  o.iterations = static_cast<int>(p.getInt("iterations"));
  o.seed = static_cast<std::uint64_t>(p.getInt("seed"));
  o.threads = static_cast<int>(p.getInt("threads"));
  o.weight = p.getChoice("weight") == "literal" ? Weight::Literal : Weight::LastFeasible;
  o.extend = p.getChoice("extend_rule") == "always" ? Extend::Always : Extend::UnlessShortFails;
  o.result = p.getChoice("result") == "literal" ? Result::Literal : Result::BestSeen;
  o.resample = p.getChoice("resample") == "multinomial" ? Resample::Multinomial : Resample::Systematic;
  if (p.isSet("theta_reward")) o.theta_reward = p.getDouble("theta_reward");
  if (p.isSet("theta_health")) o.theta_health = p.getDouble("theta_health");
  if (p.isSet("theta_energy")) o.theta_energy = p.getDouble("theta_energy");
  o.memoize = p.getBool("memoize");
  return o;
}

PlannerInfo particleFilterPlannerInfo() {
  PlannerInfo info;
  info.name = "pf";
  info.title = "Particle filter (paper)";
  info.description =
      "The paper's Algorithm 2: K particles grow route prefixes; each iteration rolls out a random "
      "completion "
      "per particle, weights it by the objective and resamples. Few calls, no proof of optimality; seeded.";
  info.params = {
      intParam("particles", 1, 10000, "10", "K, the number of particles"),
      intParam("iterations", 0, 1000, "0", "D, the number of iterations; 0: D = N, the number of candidates"),
      intParam("seed", 0, 2147483647, "1", "seed of the random streams; the same seed gives the same route"),
      intParam("threads", 1, 64, "1",
               "worker threads, each rolling out whole particles; the result is the same"),
      choiceParam("weight", {"last-feasible", "literal"},
                  "PF2: a particle's weight is the score of its last feasible test path, or of the last one "
                  "simulated (literal: the failed one)"),
      choiceParam("extend_rule", {"unless-short-fails", "always"},
                  "PF1: extend the prefix unless its shortest extension fails (l_fail >= 2), or always"),
      choiceParam(
          "result", {"best-seen", "literal"},
          "PF3: return the best feasible test path seen, or the highest-weight particle's prefix + home"),
      choiceParam("resample", {"systematic", "multinomial"}, "PF4: resampling scheme"),
      doubleParam("theta_reward", 0, 1e6, "1",
                  "PF5: weight of R in the score; unset: the scenario's planning objective"),
      doubleParam("theta_health", 0, 1e6, "0",
                  "PF5: weight of -C_h in the score; unset: the scenario's planning objective"),
      doubleParam("theta_energy", 0, 1e6, "0",
                  "PF5: weight of -C_e in the score; unset: the scenario's planning objective"),
      boolParam("memoize", true,
                "integrate identical test paths once per run (calls counts every request, calls_unique the "
                "distinct ones); false flies every repeat again from the start state"),
  };
  info.deterministic = false;  // a stochastic search; reproducible for a given seed
  info.exact = false;
  info.make = [](const PlannerParams& params) {
    return std::make_unique<ParticleFilterPlanner>(ParticleFilterPlanner::optionsFrom(params));
  };
  return info;
}

}  // namespace pdm
