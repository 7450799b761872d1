// SPDX-License-Identifier: GPL-3.0-or-later
// pdm.simulate and pdm.fly with their reports: the attributes are the keys of `simulate --json` and
// `fly --json`; the tables (trajectory, legs, telemetry) are dicts of float64 numpy arrays named as the
// columns of their CSV files, attached once when the report is made (numpy_table.h: no copy).
#include <pybind11/stl.h>

#include "bindings.h"
#include "interruptible.h"
#include "numpy_table.h"
#include "pdm/pdm.h"

namespace pdm::python {

namespace py = pybind11;

py::object noReturnObject(const api::PointOfNoReturn& p) {
  switch (p.kind) {
    case api::PointOfNoReturn::Kind::Never:
      return py::none();
    case api::PointOfNoReturn::Kind::Always:
      return py::dict(py::arg("always") = true);
    case api::PointOfNoReturn::Kind::At:
      return py::dict(py::arg("t_s") = p.t_s, py::arg("x_m") = p.x_m, py::arg("y_m") = p.y_m);
  }
  return py::none();
}

namespace {

void bindFlightReport(py::module_& m) {
  using F = api::Flight;
  py::class_<F>(m, "Flight", py::dynamic_attr(),
                "A predicted flight (`pdm simulate`); .trajectory and .legs are dicts of numpy arrays.")
      .def_readonly("status", &F::status)
      .def_property_readonly("failure",
                             [](const F& f) -> py::object {
                               if (!f.failure) return py::none();
                               return py::dict(py::arg("reason") = *f.failure,
                                               py::arg("t_s") = f.failure_t_s.value_or(0.0));
                             })
      .def_readonly("reward", &F::reward)
      .def_readonly("visited", &F::visited)
      .def_readonly("duration_s", &F::duration_s)
      .def_readonly("max_motor_temp_c", &F::max_motor_temp_c)
      .def_readonly("soc_end", &F::soc_end)
      .def_readonly("energy_index_end", &F::energy_index_end)
      .def_readonly("health_index_end", &F::health_index_end)
      .def_readonly("margin", &F::margin)
      .def_readonly("energy_wh", &F::energy_wh)
      .def_property_readonly("point_of_no_return",
                             [](const F& f) { return noReturnObject(f.point_of_no_return); })
      .def_property_readonly("battery",
                             [](const F& f) {
                               return py::dict(py::arg("capacity_ah") = f.battery.capacity_ah,
                                               py::arg("capacity_fraction") = f.battery.capacity_fraction,
                                               py::arg("resistance_factor") = f.battery.resistance_factor,
                                               py::arg("cell") = f.battery.cell);
                             })
      .def_property_readonly("events",
                             [](const F& f) {
                               py::list out;
                               for (const api::FlightEvent& e : f.events) {
                                 py::dict d(py::arg("type") = e.type, py::arg("t_s") = e.t_s);
                                 if (e.type == "failure")
                                   d["reason"] = e.reason;
                                 else
                                   d["id"] = e.id;
                                 out.append(d);
                               }
                               return out;
                             })
      .def(
          "to_json", [](const F& f, int indent) { return api::toJson(f, indent); }, py::arg("indent") = 2,
          "The JSON object `pdm simulate --json` prints.")
      .def("__repr__", [](const F& f) { return "<pdm.Flight " + f.status + ">"; });
}

void bindFlyReport(py::module_& m) {
  using R = api::FlyReport;
  py::class_<api::FaultRecord>(m, "FaultRecord")
      .def_readonly("motor", &api::FaultRecord::motor)
      .def_readonly("onset_s", &api::FaultRecord::onset_s)
      .def_readonly("efficiency", &api::FaultRecord::efficiency)
      .def_readonly("magnitude", &api::FaultRecord::magnitude)
      .def_readonly("growth_per_min", &api::FaultRecord::growth_per_min);
  py::class_<api::DetectionRecord>(m, "DetectionRecord")
      .def_readonly("t_s", &api::DetectionRecord::t_s)
      .def_readonly("motor", &api::DetectionRecord::motor)
      .def_readonly("efficiency_estimate", &api::DetectionRecord::efficiency_estimate)
      .def_readonly("false_alarm", &api::DetectionRecord::false_alarm);
  py::class_<api::ReplanRecord>(m, "ReplanRecord")
      .def_readonly("t_s", &api::ReplanRecord::t_s)
      .def_readonly("reason", &api::ReplanRecord::reason)
      .def_readonly("route", &api::ReplanRecord::route)
      .def_readonly("planner_wall_s", &api::ReplanRecord::planner_wall_s);
  py::class_<R>(m, "FlyReport", py::dynamic_attr(),
                "A rehearsed flight (`pdm fly`); .telemetry is a dict of numpy arrays, .log the JSON Lines.")
      .def_readonly("outcome", &R::outcome)
      .def_readonly("reward", &R::reward)
      .def_readonly("reward_collected", &R::reward_collected)
      .def_readonly("visited", &R::visited)
      .def_readonly("duration_s", &R::duration_s)
      .def_readonly("seed", &R::seed)
      .def_readonly("faults", &R::faults)
      .def_readonly("detections", &R::detections)
      .def_readonly("detection_delay_s", &R::detection_delay_s)
      .def_readonly("false_alarms", &R::false_alarms)
      .def_readonly("replans", &R::replans)
      .def_readonly("soc_rmse", &R::soc_rmse)
      .def_readonly("efficiency_error", &R::efficiency_error)
      .def_readonly("wall_s", &R::wall_s)
      .def_readonly("log", &R::log)
      .def(
          "to_json", [](const R& r, int indent) { return api::toJson(r, indent); }, py::arg("indent") = 2,
          "The JSON object `pdm fly --json` prints.")
      .def("__repr__", [](const R& r) { return "<pdm.FlyReport " + r.outcome + ">"; });
}

}  // namespace

void bindFlight(py::module_& m) {
  bindFlightReport(m);
  bindFlyReport(m);
  m.def(
      "simulate",
      [](const api::Scenario& scenario, std::optional<std::vector<int>> route) {
        api::SimulateRequest r{scenario, route.value_or(std::vector<int>{})};
        api::Flight f = runInterruptible([&r](std::stop_token) { return api::simulate(r); }, nullptr);
        api::Table trajectory = std::move(f.trajectory), legs = std::move(f.legs);
        py::object out = py::cast(std::move(f));
        out.attr("trajectory") = tableToDict(std::move(trajectory));
        out.attr("legs") = tableToDict(std::move(legs));
        return out;
      },
      py::arg("scenario"), py::arg("route") = py::none(),
      "Predicts a flight as `pdm simulate`: the initial route from take-off, or route (ids after the fault, "
      "ending at 1).");
  m.def(
      "fly",
      [](const api::Scenario& scenario, std::optional<std::string> planner, std::optional<double> risk,
         std::optional<std::uint64_t> seed, std::optional<py::dict> params, int threads, bool telemetry,
         bool log, const Cancel* cancel) {
        api::FlyRequest r;
        r.scenario = scenario;
        r.planner = planner.value_or("");
        r.risk = risk;
        r.seed = seed;
        if (params) r.params = paramText(*params);
        r.threads = threads;
        r.telemetry = telemetry;
        r.log = log;
        api::FlyReport report = runInterruptible(
            [&r](std::stop_token stop) {
              r.stop = stop;
              return api::fly(r);
            },
            cancel);
        api::Table table = std::move(report.telemetry);
        py::object out = py::cast(std::move(report));
        out.attr("telemetry") = tableToDict(std::move(table));
        return out;
      },
      py::arg("scenario"), py::arg("planner") = py::none(), py::arg("risk") = py::none(),
      py::arg("seed") = py::none(), py::arg("params") = py::none(), py::arg("threads") = 0,
      py::arg("telemetry") = true, py::arg("log") = true, py::arg("cancel") = nullptr,
      "Rehearses the mission as `pdm fly`: truth vehicle, fault detector, decision maker.");
}

}  // namespace pdm::python
