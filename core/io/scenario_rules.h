// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The semantic rules of a `pdm-scenario` (docs/formats.md#scenario-files-pdm-scenario-version-1) in one
// place: the allowed range of every value and the checks across values (ids, references, route ends, fault
// legs, fences, the kinematic vehicle), each with the message it reports. The loader applies them while it
// reads a file (io/scenario_reader.cpp), validate() applies them to a Scenario in memory
// (io/scenario_validator.h), so the two cannot disagree. Constants and pure functions; thread-safe.
#include <climits>
#include <string>
#include <vector>

#include "io/load_issue.h"
#include "io/value_range.h"
#include "mission/geofence.h"
#include "mission/rally_point.h"
#include "mission/scenario.h"

namespace pdm::scenario_rules {

using R = ValueRange;

inline constexpr ValueRange kId = R::closed(1.0, INT_MAX);  // waypoint, rally and route ids
inline constexpr ValueRange kHomeLat_deg = R::closed(-90.0, 90.0);
inline constexpr ValueRange kHomeLon_deg = R::closed(-180.0, 180.0);
inline constexpr ValueRange kHomeAlt_m = R::closed(-500.0, 10000.0);
inline constexpr ValueRange kMotor = R::closed(1.0, 2.0);
inline constexpr ValueRange kFaultEfficiency = R::fraction();
inline constexpr ValueRange kFaultMagnitude = R::closed(0.0, 1.0);
inline constexpr ValueRange kFaultGrowth_per_min = R::nonNegative();
inline constexpr ValueRange kOnsetFraction = R::closed(0.0, 1.0);
inline constexpr ValueRange kOnsetTime_s = R::nonNegative();
inline constexpr ValueRange kDt_s = R::openClosed(0.0, 60.0);
inline constexpr ValueRange kTolerance_m = R::positive();
inline constexpr ValueRange kObjectiveWeight = R::nonNegative();
inline constexpr ValueRange kCapacityFraction = R::openClosed(0.0, 1.5);
inline constexpr ValueRange kResistanceFactor = R::closed(0.5, 5.0);
inline constexpr ValueRange kWindSpeed_mps = R::nonNegative();
inline constexpr ValueRange kWindFrom_deg = ValueRange{0.0, 360.0, false, true};
inline constexpr ValueRange kAmbientTemp_c = R::closed(-60.0, 60.0);
// Every uncertainty.*_sigma* and sensors.*_sigma*
// (docs/formats.md#uncertainty-wind-and-the-mission-loop-scenario-keys).
inline constexpr ValueRange kSigma = R::nonNegative();
inline constexpr ValueRange kSamples = R::closed(1.0, 1e6);
inline constexpr ValueRange kRisk = R::open(0.0, 1.0);
inline constexpr ValueRange kGrowthMean_per_min = R::nonNegative();
// A gust process needs a positive correlation time; 0 is refused even without gusts (it means nothing).
inline constexpr ValueRange kGustTimeConstant_s = R::positive();
inline constexpr ValueRange kSensorRate_hz = R::openClosed(0.0, 100.0);
inline constexpr ValueRange kLatency_s = R::nonNegative();
inline constexpr ValueRange kBandQuantile = R::open(0.0, 1.0);
inline constexpr ValueRange kDeviationSamples = R::atLeast(1.0);
inline constexpr ValueRange kMinReplanInterval_s = R::nonNegative();
// A relative offset of -1 would leave no battery (or no cooling): the lower end is open.
inline constexpr ValueRange kTruthRelative = R::openClosed(-1.0, 1.0);
inline constexpr ValueRange kFenceMargin_m = R::closed(0.0, 1e5);
inline constexpr ValueRange kCircleRadius_m = R::open(0.0, 1e6);
inline constexpr ValueRange kDistance_m = R::nonNegative();  // a matrix entry
inline constexpr ValueRange kBudget = R::nonNegative();

inline const std::string kMustContainHome = "must contain the home waypoint, id 1";
inline const std::string kRouteTooShort = "must start and end at home (id 1), e.g. [1, 2, 1]";
inline const std::string kRouteStartsAtHome = "must be 1: the route starts at home";
inline const std::string kRouteEndsAtHome = "must be 1: the route ends at home";
inline const std::string kLegNotPair = "must be a pair [a, b] of waypoint ids";
inline const std::string kUncertaintyRequired =
    "is required when simulation.mode is \"stochastic\" (it says what is uncertain)";
inline const std::string kBandShape = "must be two quantiles [lo, hi] with 0 < lo < hi < 1";
inline const std::string kBandOrder = "must have lo < hi";
inline const std::string kPolygonNotSimple =
    "the polygon's edges cross or fold back (or it has no area): give a simple polygon";

std::string duplicateId(int id, const std::string& first_path);
std::string undefinedWaypoint(long long id);
std::string notALeg(long long from, long long to);
// A fault cannot make the survivor better than a healthy motor: e in (0, eta_m_nominal] (docs/formats.md).
std::string efficiencyAboveNominal(double eta_nominal);
std::string rallyIdIsWaypoints(int id);
std::string polygonTooFewPoints(std::size_t n);

// A waypoint's airspeed inside the vehicle's window at its altitude (home_alt_amsl_m + z_m); `given`: the
// file gave it (else the message names the vehicle's default). Reports under `path`.
void checkAirspeed(const Waypoint& w, bool given, const VehicleParams& vehicle, double home_alt_amsl_m,
                   const std::string& path, IssueList& issues);
// Home takes off and lands at (0, 0): each fence zone it breaks is reported under its own path.
void checkHomeInFence(const Geofence& fence, const std::string& fence_path, IssueList& issues);
// A landing site in a no-fly zone (or outside an inclusion zone) is refused, as home there is; one only
// within the margin is a warning of `validate` (mission/fence_warnings.h).
void checkRallyInFence(const Geofence& fence, const RallyPoint& p, const std::string& path,
                       IssueList& issues);
bool fencePolygonIsSimple(const FencePolygon& polygon);

// Which of the blocks the kinematic vehicle refuses are present (in the file, or set in the Scenario).
struct KinematicBlocks {
  bool planning = false;
  bool uncertainty = false, environment = false, sensors = false, dm = false, truth = false;
  bool battery_health = false, geofence = false, rally_points = false;
};
// docs/formats.md#the-kinematic-vehicle-and-the-orienteering-literatures-files: what a kinematic scenario
// may not hold and where its route ends. `s` holds what was read (an invalid route id is left out of
// s.initial_route). No-op unless s.kinematic.
void checkKinematic(const Scenario& s, const KinematicBlocks& present, IssueList& issues);

}  // namespace pdm::scenario_rules
