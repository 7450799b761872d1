// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/simulator.h"

#include "sim/cvode_integrator.h"
#include "sim/last_straight.h"
#include "sim/rosenbrock_integrator.h"
#include "sim/segment_power.h"
#include "sim/state_indices.h"
#include "sim/track_fence_check.h"
#include "sim/track_progress.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include "pdm/error.h"

namespace pdm {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kTimeEps = 1e-9;

IntegratorOptions integratorOptions(const SimulatorOptions& o, const VehicleModel& model) {
  if (!o.valid())
    throw ConfigurationError("SimulatorOptions: dt, rtol and tolerances must be > 0", "SimulatorOptions");
  IntegratorOptions io;
  io.rtol = o.rtol;
  io.max_step_s = o.max_step_s > 0.0 ? o.max_step_s : o.dt_s;
  // Absolute tolerances: each charge to the equivalent of o.voltage_tolerance_v on its capacitor (the fast
  // RC pairs matter only through their voltages), temperatures to o.temperature_tolerance_k.
  const BatteryModel& b = model.battery();
  const double dv = o.voltage_tolerance_v;
  io.atol = {dv * b.bulkCapacitance(0.5), dv * b.params().Ccp,       dv * b.params().Cs,
             o.temperature_tolerance_k,   o.temperature_tolerance_k, o.temperature_tolerance_k};
  return io;
}

std::unique_ptr<Integrator> makeIntegrator(OdeSystem& system, const SimulatorOptions& o,
                                           const VehicleModel& model) {
  const IntegratorOptions io = integratorOptions(o, model);
  if (o.integrator == IntegratorKind::Rosenbrock) return std::make_unique<RosenbrockIntegrator>(system, io);
  return std::make_unique<CvodeIntegrator>(system, io);
}

double wrapAngle(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

FailureReason failureFromRoots(const std::vector<int>& roots) {
  if (roots[kRootMotor1] < 0 || roots[kRootMotor2] < 0) return FailureReason::MotorTemperature;
  if (roots[kRootVoltage] < 0 || roots[kRootCharge] < 0) return FailureReason::EndOfDischarge;
  if (roots[kRootBatteryTemp] < 0) return FailureReason::BatteryTemperature;
  return FailureReason::None;
}

}  // namespace

Simulator::Simulator(std::shared_ptr<const VehicleModel> model, const SimulatorOptions& options)
    : model_(std::move(model)),
      options_(options),
      planner_(*model_, options.home_alt_amsl_m, options.wind, options.turn_solver),
      dynamics_(*model_),
      integrator_(makeIntegrator(dynamics_, options, *model_)),
      cells_(*integrator_, dynamics_, noise_offset_, *model_) {
  if (options_.fence && !options_.fence->empty()) detours_.emplace(planner_, *options_.fence, options_.wind);
}

bool Simulator::fenceActive(double t_s) const {
  return detours_.has_value() && t_s >= options_.fence_from_s - kTimeEps;
}

DetourPlan Simulator::planDetour(const VehicleState& start, const Waypoint& target) const {
  return fenceActive(start.t_s) ? detours_->plan(start, target) : DetourPlan{};
}

double Simulator::fenceBreachTime(const FlightSegment& seg, const Kinematics& k0, double t0, double end_s,
                                  const TrackProgress* track, const Waypoint& target) const {
  if (!fenceActive(t0)) return std::numeric_limits<double>::infinity();
  SegmentTrack t;
  const bool gusts = disturbance_ && disturbance_->hasGusts();
  if (seg.ends_at_target) {
    // The re-aimed last straight holds the ground line to the target, gusts or not.
    const Vec2 a{k0.x_m, k0.y_m}, b{target.x_m, target.y_m};
    t.duration_s = std::max(0.0, end_s - t0);
    const double d = t.duration_s;
    t.ground = [a, b, d](double s) {
      const double f = d > 0.0 ? std::min(1.0, s / d) : 1.0;
      return Vec2{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
    };
  } else if (!gusts) {
    t = steadyTrack(seg, k0, end_s - t0, options_.wind);
  } else {
    // Gusts push the aircraft off the steady track: the track as flown, by chords, with a bow allowance
    // of the steady turn's curvature plus a little for the gusts' own.
    t = steadyTrack(seg, k0, end_s - t0, options_.wind);
    if (t.shape == SegmentTrack::Shape::Line) t.curvature_per_m = 0.0;
    t.shape = SegmentTrack::Shape::Curve;
    t.curvature_per_m += 1.0 / 500.0;
    t.ground_speed_mps += disturbance_->maxGust(7200);
    t.ground = [this, seg, k0, t0, track](double s) {
      const Kinematics k = groundKinematics(seg, k0, t0, t0 + s, track);
      return Vec2{k.x_m, k.y_m};
    };
  }
  const std::optional<double> at = trackBreach(*options_.fence, t);
  return at ? t0 + *at : std::numeric_limits<double>::infinity();
}

VehicleState Simulator::missionStart(const Waypoint& home, const Waypoint& first) const {
  const VehicleParams& p = model_->params();
  VehicleState s;
  s.x_m = home.x_m;
  s.y_m = home.y_m;
  s.z_m = home.z_m;
  s.heading_rad = std::atan2(first.y_m - home.y_m, first.x_m - home.x_m);
  s.airspeed_mps = first.airspeed_mps;
  s.battery = model_->battery().initialState(p.startSoc());
  s.motor1_temp_k = s.motor2_temp_k = s.max_motor_temp_k = p.initial_motor_temp_c + kCelsiusToKelvin;
  s.drive = DriveConfig::healthy(p);
  s.visited = {home.id};
  s.reward = home.reward;
  s.min_margin = marginIndex(*model_, s);
  return s;
}

double Simulator::healthIndex(const VehicleState& s) const {
  return pdm::healthIndex(*model_, s);
}

void Simulator::setDisturbance(std::shared_ptr<const DisturbancePath> path) {
  disturbance_ = std::move(path);
  const bool offset = options_.noise == NoiseIntegration::Offset && disturbance_ && disturbance_->hasNoise();
  noise_offset_.setPath(offset ? disturbance_.get() : nullptr, model_->battery().params().CMax);
  dynamics_.setNoiseOffset(offset ? &noise_offset_ : nullptr);
}

void Simulator::restartIntegrator(const VehicleState& s) {
  auto y = s.toArray();
  noise_offset_.apply(s.t_s, y.data(), -1.0);
  integrator_->reset(s.t_s, y.data());
  cells_.forget();
}

void Simulator::readIntegrator(VehicleState& s) {
  std::array<double, kStateSize> y;
  const double* u = integrator_->state();
  for (int i = 0; i < kStateSize; ++i) y[static_cast<std::size_t>(i)] = u[i];
  noise_offset_.apply(s.t_s, y.data(), +1.0);
  s.setContinuous(y.data());
}

void Simulator::recordSample(const VehicleState& s, Trajectory& record) const {
  if (!record.samples.empty() && std::abs(record.samples.back().t_s - s.t_s) < kTimeEps) return;
  const auto y = s.toArray();
  const FlightOutputs o = dynamics_.outputs(s.t_s, y.data());
  TrajectorySample r;
  r.t_s = s.t_s;
  r.x_m = s.x_m;
  r.y_m = s.y_m;
  r.z_m = s.z_m;
  r.airspeed_mps = s.airspeed_mps;
  r.heading_deg = std::fmod(450.0 - s.heading_rad * kRadToDeg, 360.0);
  r.gamma_deg = current_segment_.gamma_rad * kRadToDeg;
  r.bank_deg = -current_segment_.turn_sign * current_segment_.bank_rad * kRadToDeg;  // right wing down > 0
  r.lift_n = o.lift_n;
  r.drag_n = o.drag_n;
  r.thrust_n = o.thrust_n;
  r.current_a = o.current_a;
  r.voltage_v = o.voltage_v;
  r.soc = o.soc;
  r.battery_temp_c = s.battery.temp_k - kCelsiusToKelvin;
  r.motor1_temp_c = s.motor1_temp_k - kCelsiusToKelvin;
  r.motor2_temp_c = s.motor2_temp_k - kCelsiusToKelvin;
  r.energy_index = energyIndex(s);
  r.health_index = healthIndex(s);
  r.segment = segment_counter_;
  record.samples.push_back(r);
}

LegOutcome Simulator::flyLeg(const VehicleState& start, const Waypoint& target, Trajectory* record) {
  return flyDetoured(start, target, std::numeric_limits<double>::infinity(), record);
}

LegOutcome Simulator::flyLegFor(const VehicleState& start, const Waypoint& target, double duration_s,
                                Trajectory* record) {
  return flyDetoured(start, target, duration_s, record);
}

LegOutcome Simulator::flyDetoured(const VehicleState& start, const Waypoint& target, double stop_after_s,
                                  Trajectory* record) {
  const DetourPlan detour = planDetour(start, target);
  if (!detour.ok()) {
    LegOutcome out;
    out.end = start;
    out.failure = detour.failure;
    out.failure_time_s = start.t_s;
    if (record) {
      recordSample(start, *record);
      record->events.push_back({TrajectoryEvent::Type::Failure, start.t_s, target.id, detour.failure});
    }
    return out;
  }
  // The same detour points for the same start: flyLegFor of a part of the leg flies what flyLeg flew.
  const double t_stop = start.t_s + stop_after_s;
  VehicleState s = start;
  for (const Waypoint& via : detour.vias) {
    LegOutcome part = fly(s, via, t_stop - s.t_s, record);
    part.detour = detour.vias;
    if (!part.ok() || part.end.t_s >= t_stop - kTimeEps) return part;
    s = std::move(part.end);
  }
  LegOutcome out = fly(s, target, t_stop - s.t_s, record);
  out.detour = detour.vias;
  return out;
}

bool Simulator::flyable(const FlightSegment& seg, double airspeed_mps, const DriveConfig& drive) const {
  return segmentThrust(*model_, seg, airspeed_mps) <=
         model_->propulsion().maxThrust(airspeed_mps, drive) * (1.0 + 1e-9);
}

double Simulator::nextGridStop(double t_s) const {
  double next = std::numeric_limits<double>::infinity();
  if (disturbance_ && disturbance_->hasNoise() && !noise_offset_.active())
    next = disturbance_->nextCellStart(t_s);
  return std::min(next, nextGrowthStep(faults_, t_s));
}

double Simulator::nextNoiseSample(double t_s) const {
  return noise_offset_.active() ? disturbance_->nextCellStart(t_s) : std::numeric_limits<double>::infinity();
}

void Simulator::applyGrid(VehicleState& s) {
  if (disturbance_ && disturbance_->hasNoise() && !noise_offset_.active()) {
    const bool started = s.t_s >= disturbance_->origin() - kTimeEps;
    dynamics_.setNoise(started ? disturbance_->cell(disturbance_->cellIndex(s.t_s)) : DisturbanceCell{},
                       started);
  }
  if (std::any_of(faults_.begin(), faults_.end(), [](const TimedFault& f) { return f.grows(); })) {
    s.drive = driveAt(faults_, model_->params(), s.t_s);
    dynamics_.setDrive(s.drive);
  }
}

Kinematics Simulator::groundKinematics(const FlightSegment& seg, const Kinematics& k0, double t0, double t,
                                       const TrackProgress* track) const {
  if (track) {
    // Crabbed along the ground track: the altitude follows the share of the track flown.
    Kinematics k = k0;
    const double d = track->distanceAt(t);
    k.x_m += d * std::cos(seg.track_heading_rad);
    k.y_m += d * std::sin(seg.track_heading_rad);
    k.z_m += seg.track_climb_m * d / seg.track_length_m;
    k.heading_rad = track->airHeadingAt(t);
    k.airspeed_mps = seg.start_speed_mps;
    return k;
  }
  Kinematics k = kinematicsAfter(seg, k0, t - t0);
  const WindVector& w = options_.wind;
  if (!w.calm()) {  // the air mass carries the aircraft
    k.x_m += w.east_mps * (t - t0);
    k.y_m += w.north_mps * (t - t0);
  }
  if (disturbance_ && disturbance_->hasGusts()) {
    const WindVector d = disturbance_->gustDisplacement(t0, t);
    k.x_m += d.east_mps;
    k.y_m += d.north_mps;
  }
  return k;
}

struct Simulator::ActiveSegment {
  FlightSegment seg;  // as planned, or as aimed when it is the last straight
  bool watch_target = false;
  double target_length_m = 0.0;
  std::optional<TrackProgress> track;
  Kinematics k0;
  double t0 = 0.0;
  double wind_stop = 0.0;   // when a tracked straight can no longer hold its track (+inf: never)
  double seg_end = 0.0;     // the planned end, with a margin for the target's root when it is watched
  double fence_stop = 0.0;  // when the track breaks the fence (+inf: never)
  bool arrived = false;
  [[nodiscard]] const TrackProgress* trackOrNull() const { return track ? &*track : nullptr; }
};

bool Simulator::beginSegment(const FlightSegment& planned, const Waypoint& target, VehicleState& s,
                             ActiveSegment& a) {
  a.seg = planned;
  FlightSegment& seg = a.seg;
  if (seg.ends_at_target) {
    const AimedStraight aim = aimLastStraight(seg, s.kinematics(), target, options_.wind);
    if (aim.wind_failure) return false;
    seg = aim.segment;
    s.heading_rad = aim.heading_rad;
    a.target_length_m = aim.length_m;
    a.watch_target = aim.aimed();
    if (a.watch_target && seg.tracks_ground) {
      a.track.emplace(s.t_s, aim.length_m, seg.track_heading_rad,
                      seg.start_speed_mps * std::cos(seg.gamma_rad), options_.wind, disturbance_.get());
      if (std::isfinite(a.track->arrivalTime())) seg.duration_s = a.track->arrivalTime() - s.t_s;
    }
  }
  a.k0 = s.kinematics();
  a.t0 = s.t_s;
  current_segment_ = seg;
  dynamics_.setSegment(seg, s.drive, a.t0);
  dynamics_.setTarget(a.watch_target, a.target_length_m, a.trackOrNull());
  applyGrid(s);
  // The thrust, hence the current, jumps between segments: restart the multistep history.
  restartIntegrator(s);
  ++segment_counter_;
  // With the target watched, allow a margin past the planned end for the root to be located.
  a.wind_stop = a.track ? a.track->windFailureTime() : std::numeric_limits<double>::infinity();
  a.seg_end = std::min(a.t0 + seg.duration_s + (a.watch_target ? 1.0 : 0.0), a.wind_stop);
  a.arrived = !a.watch_target && seg.ends_at_target;
  // Where the track would break the fence, the flight fails there (the segment is known in advance).
  a.fence_stop = fenceBreachTime(seg, a.k0, a.t0, seg.ends_at_target ? a.t0 + seg.duration_s : a.seg_end,
                                 a.trackOrNull(), target);
  return true;
}

double Simulator::nextStop(const ActiveSegment& a, const VehicleState& s, double t_stop,
                           const Trajectory* record, double& onset, double& grid) const {
  double t_next = std::min({a.seg_end, t_stop, a.fence_stop});
  // An onset that leaves the drive as it is (a weaker fault of the failed motor) changes nothing: the
  // integrator does not even stop there unless the flight is recorded (for its event), so that adding
  // such a fault gives the same numbers bit for bit.
  onset = std::numeric_limits<double>::infinity();
  for (const TimedFault& f : faults_)
    if (f.onset_s > s.t_s + kTimeEps && f.onset_s <= t_next && f.onset_s < onset &&
        (record || driveChangesAt(f.onset_s)))
      onset = f.onset_s;
  t_next = std::min(t_next, onset);
  grid = nextGridStop(s.t_s);
  if (grid < t_next - kTimeEps) t_next = grid;
  if (record) {
    const double next_sample = (std::floor(s.t_s / options_.dt_s + kTimeEps) + 1.0) * options_.dt_s;
    if (next_sample < t_next - kTimeEps) t_next = next_sample;
  }
  return t_next;
}

bool Simulator::applyOnset(const ActiveSegment& a, const std::vector<FlightSegment>& plan, std::size_t index,
                           double onset_s, Trajectory* record, VehicleState& s) {
  const DriveConfig drive = driveAt(faults_, model_->params(), s.t_s);
  if (drive != s.drive) {
    s.drive = drive;
    dynamics_.setDrive(s.drive);
    restartIntegrator(s);
  }
  if (record) {
    recordSample(s, *record);
    for (const TimedFault& f : faults_)
      if (std::abs(f.onset_s - onset_s) < kTimeEps)
        record->events.push_back({TrajectoryEvent::Type::FaultOnset, s.t_s, f.motor, FailureReason::None});
  }
  return !restFlyable(a.seg, dynamics_.airspeedAt(s.t_s), plan, index, s.drive);
}

Simulator::SegmentEnd Simulator::flySegment(const std::vector<FlightSegment>& plan, std::size_t index,
                                            const Waypoint& target, double t_stop, Trajectory* record,
                                            VehicleState& s, FailureReason& failure) {
  auto failed = [&](FailureReason reason) {
    failure = reason;
    return SegmentEnd::Failed;
  };
  ActiveSegment a;
  if (!beginSegment(plan[index], target, s, a)) return failed(FailureReason::Wind);
  const FlightSegment& seg = a.seg;

  while (true) {
    double onset = 0.0, grid = 0.0;
    const double t_next = nextStop(a, s, t_stop, record, onset, grid);
    // Noise in closed form: the state is still sampled at every cell boundary (for the running maximum of
    // the motor temperatures and the margin, as a restart per cell sees them), by interpolation only.
    // Unrecorded, CVODE steps on its own and each step's cells are read from its interpolant: no return
    // per cell, and events are located over whole steps. The first call after a restart still ends at the
    // first cell, because CVODE sizes its first step by that call's end (the same steps as before, so the
    // same numbers up to where an event is located within a step).
    const double noise_cell = nextNoiseSample(s.t_s);
    const bool by_steps =
        options_.noise_cells_by_step && !record && noise_cell < t_next - kTimeEps && integrator_->stepped();
    const double t_out = noise_cell < t_next - kTimeEps && !by_steps ? noise_cell : t_next;
    const bool at_onset = std::abs(t_out - onset) < kTimeEps;
    const Integrator::Advance adv =
        by_steps ? integrator_->step(t_next) : integrator_->advance(t_out, t_next);
    if (by_steps) {
      const auto missed = cells_.read(adv, t_next, *disturbance_, s, [](const std::vector<int>& roots) {
        return failureFromRoots(roots) != FailureReason::None;
      });
      if (missed) {  // a limit crossed and left within the step: s is at the crossing
        s.setKinematics(groundKinematics(seg, a.k0, a.t0, s.t_s, a.trackOrNull()));
        return failed(failureFromRoots(missed->roots));
      }
    }
    if (!record && noise_offset_.active() && options_.noise_cells_by_step) cells_.checkpoint(adv.t);
    if (by_steps && adv.status == Integrator::Status::ReachedTime && adv.t < t_next - kTimeEps) continue;
    s.t_s = adv.t;
    readIntegrator(s);
    // A noise cell's sample reads the margin and the temperatures only: the position waits for the next
    // stop (a pure function of the time within the segment, so the numbers are the same).
    const bool cell_sample = adv.status == Integrator::Status::ReachedTime && t_out < t_next - kTimeEps &&
                             std::abs(s.t_s - t_out) < kTimeEps;
    if (!cell_sample || record) s.setKinematics(groundKinematics(seg, a.k0, a.t0, s.t_s, a.trackOrNull()));
    s.min_margin = std::min(s.min_margin, marginIndex(*model_, s));
    if (adv.status == Integrator::Status::Error) return failed(FailureReason::Integration);
    if (adv.status == Integrator::Status::Root) {
      const FailureReason reason = failureFromRoots(adv.roots);
      if (reason != FailureReason::None) return failed(reason);
      if (a.watch_target && adv.roots[kRootTarget] < 0) {
        a.arrived = true;
        break;
      }
      continue;  // a limit crossed upward (cooling, recharging): nothing happens
    }
    if (s.t_s >= a.fence_stop - kTimeEps && a.fence_stop < t_stop) return failed(FailureReason::Geofence);
    if (s.t_s >= t_stop - kTimeEps) {
      if (record) recordSample(s, *record);
      return SegmentEnd::Stopped;
    }
    if (cell_sample) {
      if (record) recordSample(s, *record);
      continue;
    }
    if (at_onset && std::abs(s.t_s - onset) < kTimeEps) {
      if (applyOnset(a, plan, index, onset, record, s)) {
        s.heading_rad = wrapAngle(s.heading_rad);
        return SegmentEnd::Replan;
      }
      continue;
    }
    if (std::abs(s.t_s - grid) < kTimeEps) {
      // A new cell of process noise or of a growing fault: the right-hand side changes here.
      applyGrid(s);
      if (!flyable(seg, dynamics_.airspeedAt(s.t_s), s.drive)) return failed(FailureReason::Thrust);
      restartIntegrator(s);
      if (record) recordSample(s, *record);
      continue;
    }
    if (record) recordSample(s, *record);
    if (s.t_s >= a.wind_stop - kTimeEps) return failed(FailureReason::Wind);
    if (s.t_s >= a.seg_end - kTimeEps) break;
  }
  s.heading_rad = wrapAngle(s.heading_rad);
  if (seg.ends_at_target && !a.arrived) return failed(FailureReason::NotHome);
  return SegmentEnd::Done;
}

bool Simulator::driveChangesAt(double t_s) const {
  return driveAt(faults_, model_->params(), t_s) != driveAt(faults_, model_->params(), t_s - 1e-6);
}

bool Simulator::restFlyable(const FlightSegment& current, double airspeed_mps,
                            const std::vector<FlightSegment>& plan, std::size_t index,
                            const DriveConfig& drive) const {
  if (!flyable(current, airspeed_mps, drive)) return false;
  for (std::size_t k = index + 1; k < plan.size(); ++k) {
    const FlightSegment& seg = plan[k];
    if (!flyable(seg, seg.start_speed_mps, drive)) return false;
    if (seg.kind == SegmentKind::Accelerate &&
        !flyable(seg, seg.start_speed_mps + seg.accel_mps2 * seg.duration_s, drive))
      return false;
  }
  return true;
}

LegOutcome Simulator::fly(const VehicleState& start, const Waypoint& target, double stop_after_s,
                          Trajectory* record) {
  LegOutcome out;
  out.end = start;
  VehicleState& s = out.end;
  const double t_stop = s.t_s + stop_after_s;
  auto fail = [&](FailureReason reason) {
    out.failure = reason;
    out.failure_time_s = s.t_s;
    if (record) {
      recordSample(s, *record);
      record->events.push_back({TrajectoryEvent::Type::Failure, s.t_s, target.id, reason});
    }
    return out;
  };

  LegPlan plan = planner_.plan(s, target);
  if (!plan.ok()) return fail(plan.failure);
  if (record && record->samples.empty()) {
    current_segment_ = plan.segments.front();
    dynamics_.setSegment(current_segment_, s.drive, s.t_s);
    recordSample(s, *record);
  }

  std::size_t next = 0;
  while (next < plan.segments.size()) {
    FailureReason reason = FailureReason::None;
    switch (flySegment(plan.segments, next++, target, t_stop, record, s, reason)) {
      case SegmentEnd::Done:
        break;
      case SegmentEnd::Stopped:
        return out;
      case SegmentEnd::Failed:
        return fail(reason);
      case SegmentEnd::Replan:
        // A fault changed the drive and the planned rest of the leg needs more thrust than it gives: the
        // rest is planned again from here with the new drive (a shallower climb, or no leg at all).
        plan = planner_.plan(s, target);
        if (!plan.ok()) return fail(plan.failure);
        next = 0;
        break;
    }
  }

  const bool within = std::abs(s.x_m - target.x_m) <= options_.tolerance_x_m &&
                      std::abs(s.y_m - target.y_m) <= options_.tolerance_y_m &&
                      std::abs(s.z_m - target.z_m) <= options_.tolerance_z_m;
  if (!within) return fail(FailureReason::NotHome);
  // A detour point (id 0) is no waypoint: nothing is visited there.
  if (target.id > 0 && !s.hasVisited(target.id)) {
    s.visited.push_back(target.id);
    s.reward += target.reward;
  }
  if (record) {
    recordSample(s, *record);
    if (target.id > 0)
      record->events.push_back(
          {TrajectoryEvent::Type::WaypointReached, s.t_s, target.id, FailureReason::None});
  }
  return out;
}

}  // namespace pdm
