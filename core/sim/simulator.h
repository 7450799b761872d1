// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The vehicle simulator (paper Section 6): flies one leg at a time from a predicted state, integrating the
// continuous state with CVODE (BDF; on the planning samples RODAS3, sim/rosenbrock_integrator.h) and
// stopping at the first failure event. Legs are cut into constant segments by the LegPlanner; faults switch
// the drive at their onset time (sim/timed_fault.h: several compose), and when the new drive cannot fly the
// rest of the planned leg that rest is planned again. Owns one integrator: one Simulator per thread; the
// vehicle model is shared read-only.
#include <memory>
#include <optional>
#include <vector>

#include "mission/fence_geometry.h"
#include "model/vehicle_model.h"
#include "sim/detour_planner.h"
#include "sim/disturbance_path.h"
#include "sim/flight_dynamics.h"
#include "sim/integrator.h"
#include "sim/leg_planner.h"
#include "sim/step_cell_reader.h"
#include "sim/timed_fault.h"
#include "sim/trajectory.h"
#include "sim/vehicle_state.h"
#include "sim/waypoint.h"
#include "sim/wind.h"

namespace pdm {

enum class NoiseIntegration { Offset, RestartPerCell };
// CVODE's BDF (the reference) or the RODAS3 Rosenbrock method (sim/rosenbrock_integrator.h),
// docs/simulator.md#numerics.
enum class IntegratorKind { Cvode, Rosenbrock };

struct SimulatorOptions {
  double dt_s = 5.0;  // output interval and largest internal step (the paper: 5 s)
  // The integrator's largest internal step where it may exceed dt_s (the planning samples and the loop's band
  // samples, docs/simulator.md#numerics); 0: dt_s.
  double max_step_s = 0.0;
  double rtol = 1e-5;
  double voltage_tolerance_v = 1e-3;  // absolute accuracy of each battery voltage term
  double temperature_tolerance_k = 1e-3;
  double tolerance_x_m = 50.0, tolerance_y_m = 50.0, tolerance_z_m = 20.0;
  double home_alt_amsl_m = 0.0;
  WindVector wind;  // the steady (mean) wind: the forecast, or a sample's
  // How the roll-out of a turn in wind is found (sim/wind_turn.h): Newton, or the reference scan.
  TurnSolver turn_solver = TurnSolver::Newton;
  // How an uncertainty sample's process noise (rates held per 1 s cell) is integrated: in closed form, the
  // integrator carrying the state less the integrated noise and never restarting for it (sim/noise_offset.h),
  // or with a restart of the integrator at every cell (the reference). docs/simulator.md#numerics.
  NoiseIntegration noise = NoiseIntegration::Offset;
  // In closed form, how the state is read at each cell boundary of an unrecorded flight: from the
  // interpolant of CVODE's own steps (true), or by a call that ends at every boundary (false: the scheme
  // before, kept for comparison; it splits every step's event search at the boundaries). The same steps.
  bool noise_cells_by_step = true;
  // Which integrator flies the legs: CVODE for deterministic, truth and reference flights and the predictors;
  // RODAS3 for the planning samples and the loop's band samples, where its difference from CVODE is measured.
  IntegratorKind integrator = IntegratorKind::Cvode;
  // The geofence (docs/simulator.md, "Geofences"; nullptr: none), kept by every leg that starts at or after
  // fence_from_s: detoured around its zones, failing with Geofence where the track would still break it.
  std::shared_ptr<const FenceGeometry> fence;
  double fence_from_s = 0.0;
  [[nodiscard]] bool valid() const {
    return dt_s > 0 && rtol > 0 && voltage_tolerance_v > 0 && temperature_tolerance_k > 0 &&
           tolerance_x_m > 0 && tolerance_y_m > 0 && tolerance_z_m > 0;
  }
};

struct LegOutcome {
  FailureReason failure = FailureReason::None;
  double failure_time_s = 0.0;
  VehicleState end;              // at arrival, or at the failure
  std::vector<Waypoint> detour;  // the detour points the leg flew through before its target (id 0)
  [[nodiscard]] bool ok() const { return failure == FailureReason::None; }
};

class Simulator {
 public:
  Simulator(std::shared_ptr<const VehicleModel> model, const SimulatorOptions& options);

  void setTimedFaults(std::vector<TimedFault> faults) { faults_ = std::move(faults); }
  // The gusts and process noise of an uncertainty sample (nullptr: none). Shared, read-only.
  void setDisturbance(std::shared_ptr<const DisturbancePath> path);
  [[nodiscard]] const std::shared_ptr<const DisturbancePath>& disturbance() const { return disturbance_; }
  [[nodiscard]] const std::vector<TimedFault>& timedFaults() const { return faults_; }

  // Airborne over home at `home`'s altitude, at `airspeed_mps`, heading toward `first`; full pack.
  [[nodiscard]] VehicleState missionStart(const Waypoint& home, const Waypoint& first) const;

  [[nodiscard]] LegPlan planLeg(const VehicleState& start, const Waypoint& target) const {
    return planner_.plan(start, target);
  }
  // Flies start -> target (through detour points where the fence needs them). With `record`, appends
  // samples every dt and at events.
  LegOutcome flyLeg(const VehicleState& start, const Waypoint& target, Trajectory* record = nullptr);
  // Flies only the first `duration_s` of the leg start -> target (the initial route up to a fault).
  LegOutcome flyLegFor(const VehicleState& start, const Waypoint& target, double duration_s,
                       Trajectory* record = nullptr);
  // The detour points a leg from `start` would fly through (none without a fence in force then).
  [[nodiscard]] DetourPlan planDetour(const VehicleState& start, const Waypoint& target) const;
  // Legs starting at or after t_s keep the fence (the mission loop moves it to its first replanning).
  void setFenceFrom(double t_s) { options_.fence_from_s = t_s; }
  // Whether the fence constrains a flight at mission time t_s.
  [[nodiscard]] bool fenceActive(double t_s) const;

  [[nodiscard]] const VehicleModel& model() const { return *model_; }
  [[nodiscard]] const SimulatorOptions& options() const { return options_; }
  [[nodiscard]] long integratorSteps() const { return integrator_->totalSteps(); }
  [[nodiscard]] const Integrator::Stats& integratorStats() const { return integrator_->stats(); }
  [[nodiscard]] double healthIndex(const VehicleState& s) const;
  [[nodiscard]] double energyIndex(const VehicleState& s) const {
    return model_->battery().energyIndex(s.battery);
  }
  void recordSample(const VehicleState& s, Trajectory& record) const;

 private:
  enum class SegmentEnd { Done, Stopped, Failed, Replan };

  LegOutcome fly(const VehicleState& start, const Waypoint& target, double stop_after_s, Trajectory* record);
  // The leg through its detour points, each flown by fly().
  LegOutcome flyDetoured(const VehicleState& start, const Waypoint& target, double stop_after_s,
                         Trajectory* record);
  // When the ground track of `seg` from k0 at t0 first breaks the fence (+inf: never, or no fence then).
  [[nodiscard]] double fenceBreachTime(const FlightSegment& seg, const Kinematics& k0, double t0,
                                       double end_s, const TrackProgress* track,
                                       const Waypoint& target) const;
  // Flies segment `index` of `plan` from `s` (updated in place) until its end, the stop time, a failure
  // (`failure` set) or a fault onset after which the planned rest of the leg cannot be flown (Replan).
  SegmentEnd flySegment(const std::vector<FlightSegment>& plan, std::size_t index, const Waypoint& target,
                        double t_stop, Trajectory* record, VehicleState& s, FailureReason& failure);
  // What flySegment's steps share about the segment in flight (defined in simulator.cpp; it lives on
  // flySegment's stack because the dynamics keep a pointer to its track).
  struct ActiveSegment;
  // Aims a last straight, hands the segment to the dynamics and the integrator, and finds the times the
  // segment must stop at. False when no straight reaches the target in the wind.
  bool beginSegment(const FlightSegment& planned, const Waypoint& target, VehicleState& s, ActiveSegment& a);
  // The next time the integrator must stop at (segment end, stop time, fence, an onset, the grid, a sample);
  // `onset` and `grid` receive the onset and grid times it considered.
  [[nodiscard]] double nextStop(const ActiveSegment& a, const VehicleState& s, double t_stop,
                                const Trajectory* record, double& onset, double& grid) const;
  // The drive after a fault onset at `onset_s`, the onset recorded; true when the planned rest of the leg
  // cannot be flown with it (a replan is needed).
  bool applyOnset(const ActiveSegment& a, const std::vector<FlightSegment>& plan, std::size_t index,
                  double onset_s, Trajectory* record, VehicleState& s);
  // Whether a fault's onset at t_s changes the drive in force just before it.
  [[nodiscard]] bool driveChangesAt(double t_s) const;
  // Whether `drive` can fly the rest of the current segment (at `airspeed_mps`) and the segments after it.
  [[nodiscard]] bool restFlyable(const FlightSegment& current, double airspeed_mps,
                                 const std::vector<FlightSegment>& plan, std::size_t index,
                                 const DriveConfig& drive) const;
  // Ground position, heading and speed `t - t0` into a segment that began at k0 (drift and gusts added).
  [[nodiscard]] Kinematics groundKinematics(const FlightSegment& seg, const Kinematics& k0, double t0,
                                            double t, const TrackProgress* track) const;
  // The next time after t at which a 1 s grid changes the dynamics (process noise, a growing fault).
  [[nodiscard]] double nextGridStop(double t_s) const;
  // The next cell boundary after t of noise in closed form, where the state is sampled without a restart
  // (infinity otherwise).
  [[nodiscard]] double nextNoiseSample(double t_s) const;
  // Applies the grid cell that starts at t: noise rates and the drive of a growing fault.
  void applyGrid(VehicleState& s);
  // The integrator restarted from, and read back into, the state y (it carries y - Z(t) when the noise is
  // in closed form).
  void restartIntegrator(const VehicleState& s);
  void readIntegrator(VehicleState& s);
  // Whether the drive `s.drive` can give the thrust `seg` needs at its present airspeed.
  [[nodiscard]] bool flyable(const FlightSegment& seg, double airspeed_mps, const DriveConfig& drive) const;

  std::shared_ptr<const VehicleModel> model_;
  SimulatorOptions options_;
  LegPlanner planner_;
  std::optional<DetourPlanner> detours_;  // with a fence
  FlightDynamics dynamics_;
  std::unique_ptr<Integrator> integrator_;
  std::vector<TimedFault> faults_;
  std::shared_ptr<const DisturbancePath> disturbance_;
  NoiseOffset noise_offset_;
  StepCellReader cells_;  // the noise cells within the integrator's steps (an unrecorded flight)
  int segment_counter_ = 0;
  FlightSegment current_segment_;
};

}  // namespace pdm
