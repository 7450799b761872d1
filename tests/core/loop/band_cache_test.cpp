// SPDX-License-Identifier: GPL-3.0-or-later
// The shared take-off band (loop/band_cache.h): computed once per key, and flights that share it fly
// exactly as flights that compute their own; the open loop's skipped bands change nothing.
#include "loop/band_cache.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "loop/flight_log.h"
#include "loop/flight_runner.h"
#include "parallel/worker_pool.h"
#include "planning/planner_registry.h"
#include "support/fast_flight_options.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

BandCache::Curves bandCacheCurvesAt(double t_s) {
  auto c = std::make_shared<BandedCurves>();
  c->t_s = {t_s};
  return c;
}

TEST(BandCache, ComputesEachKeyOnceAndCountsTheHits) {
  BandCache cache;
  int calls = 0;
  const auto a1 = cache.getOrCompute("a", [&] {
    ++calls;
    return bandCacheCurvesAt(1.0);
  });
  const auto a2 = cache.getOrCompute("a", [&] {
    ++calls;
    return bandCacheCurvesAt(2.0);
  });
  const auto b = cache.getOrCompute("b", [&] {
    ++calls;
    return bandCacheCurvesAt(3.0);
  });
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(a1, a2);  // the very curves computed first
  EXPECT_EQ(b->t_s.front(), 3.0);
  EXPECT_EQ(cache.computed(), 2);
  EXPECT_EQ(cache.hits(), 1);
}

TEST(BandCache, AFailedComputationIsNotKept) {
  BandCache cache;
  EXPECT_THROW((void)cache.getOrCompute("a", []() -> BandCache::Curves { throw std::runtime_error("x"); }),
               std::runtime_error);
  EXPECT_EQ(cache.getOrCompute("a", [] { return bandCacheCurvesAt(4.0); })->t_s.front(), 4.0);
  EXPECT_EQ(cache.computed(), 1);
  EXPECT_EQ(cache.hits(), 0);
}

TEST(BandCache, CallersOfOneKeyOnTwoThreadsComputeItOnce) {
  BandCache cache;
  std::atomic<int> calls = 0;
  std::vector<BandCache::Curves> got(16);
  WorkerPool pool(2);
  pool.parallelFor(got.size(), [&](std::size_t i) {
    got[i] = cache.getOrCompute("k", [&] {
      ++calls;
      return bandCacheCurvesAt(5.0);
    });
  });
  EXPECT_EQ(calls.load(), 1);
  for (const auto& c : got) EXPECT_EQ(c, got.front());
  EXPECT_EQ(cache.hits(), 15);
}

// A fast DM (few samples, a narrow beam): the comparison needs equal flights, not good ones.
FlightOptions bandCacheFlightOptions() {
  FlightOptions o = test::fastFlightOptions();
  o.dm.samples = 10;
  o.dm.band_samples = 60;
  o.dm.threads = 1;
  o.dm.params = makePlannerRegistry().paramsFor("beam");
  o.dm.params.set("max_width", "4");
  o.record_bands = true;
  return o;
}

void expectSameBandCacheFlight(const FlightResult& a, const FlightResult& b, const char* mode) {
  EXPECT_EQ(flightLogLines(a.events), flightLogLines(b.events)) << mode;
  EXPECT_EQ(a.outcome, b.outcome) << mode;
  EXPECT_EQ(a.reward, b.reward) << mode;
  EXPECT_EQ(a.duration_s, b.duration_s) << mode;
  EXPECT_EQ(a.soc_rmse, b.soc_rmse) << mode;
  ASSERT_EQ(a.bands.size(), b.bands.size()) << mode;
  for (std::size_t i = 0; i < a.bands.size(); ++i) {
    ASSERT_TRUE(a.bands[i].curves && b.bands[i].curves) << mode;
    EXPECT_EQ(a.bands[i].curves->t_s, b.bands[i].curves->t_s) << mode << " band " << i;
    for (std::size_t q = 0; q < kBandQuantities; ++q)
      EXPECT_EQ(a.bands[i].curves->bands[q].quantiles, b.bands[i].curves->bands[q].quantiles)
          << mode << " band " << i << " quantity " << q;
  }
}

TEST(BandCache, ModesOfOneSeedShareTheTakeOffBandAndFlyAsWithTheirOwn) {
  const Scenario faulty = test::bundledScenario("paper-10wp-uncertain");
  Scenario healthy = faulty;
  healthy.faults.clear();
  FlightOptions closed = bandCacheFlightOptions();
  FlightOptions deterministic = closed;
  deterministic.dm.risk_aware = false;
  const auto cache = std::make_shared<BandCache>();
  struct Mode {
    const char* name;
    const Scenario* scenario;
    FlightOptions options;
  };
  for (const Mode& m : {Mode{"closed", &faulty, closed}, Mode{"deterministic", &faulty, deterministic},
                        Mode{"healthy", &healthy, closed}}) {
    FlightOptions shared = m.options;
    shared.dm.first_band_cache = cache;
    const FlightResult own = flyMission(*m.scenario, 3, m.options);
    const FlightResult with_cache = flyMission(*m.scenario, 3, shared);
    ASSERT_FALSE(own.bands.empty()) << m.name;
    expectSameBandCacheFlight(own, with_cache, m.name);
  }
  EXPECT_EQ(cache->computed(), 1) << "the three modes' take-off bands are one";
  EXPECT_EQ(cache->hits(), 2);
  // Another seed is another truth and another belief: its own band.
  FlightOptions shared = closed;
  shared.dm.first_band_cache = cache;
  (void)flyMission(faulty, 4, shared);
  EXPECT_EQ(cache->computed(), 2);
}

TEST(BandCache, TheOpenLoopFliesTheSameWithoutItsBands) {
  const Scenario sc = test::bundledScenario("paper-10wp-uncertain");
  FlightOptions with_bands = bandCacheFlightOptions();
  with_bands.open_loop = true;
  FlightOptions without = with_bands;
  without.record_bands = false;  // the open loop then computes no band at all
  const FlightResult a = flyMission(sc, 2, with_bands);
  const FlightResult b = flyMission(sc, 2, without);
  EXPECT_EQ(a.bands.size(), 2u);  // take-off and the replanning on the fault
  EXPECT_TRUE(b.bands.empty());
  EXPECT_EQ(flightLogLines(a.events), flightLogLines(b.events));
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.reward, b.reward);
  EXPECT_EQ(a.duration_s, b.duration_s);
}

}  // namespace
}  // namespace pdm
