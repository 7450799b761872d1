// SPDX-License-Identifier: GPL-3.0-or-later
// pdm.predict and pdm.battery with their reports: the attributes are the keys of `predict --json` and
// `battery --json`; the curves dicts of float64 numpy arrays named as the columns of their CSV files.
#include <pybind11/stl.h>

#include "bindings.h"
#include "interruptible.h"
#include "numpy_table.h"
#include "pdm/pdm.h"

namespace pdm::python {

namespace py = pybind11;

namespace {

void bindSummary(py::module_& m) {
  py::class_<api::Summary>(m, "Summary", "A sampled quantity: mean and quantiles (type 7).")
      .def_readonly("mean", &api::Summary::mean)
      .def_readonly("p5", &api::Summary::p5)
      .def_readonly("p25", &api::Summary::p25)
      .def_readonly("p50", &api::Summary::p50)
      .def_readonly("p75", &api::Summary::p75)
      .def_readonly("p95", &api::Summary::p95)
      .def("__repr__", [](const api::Summary& s) {
        return "<pdm.Summary mean " + py::str(py::float_(s.mean)).cast<std::string>() + ", p5 " +
               py::str(py::float_(s.p5)).cast<std::string>() + ", p95 " +
               py::str(py::float_(s.p95)).cast<std::string>() + ">";
      });
}

void bindPrediction(py::module_& m) {
  using P = api::Prediction;
  py::class_<P>(
      m, "Prediction", py::dynamic_attr(),
      "A route under uncertainty (`pdm predict`); .curves is a dict of numpy arrays when asked for.")
      .def_readonly("method", &P::method)
      .def_readonly("samples", &P::samples)
      .def_readonly("seed", &P::seed)
      .def_readonly("risk", &P::risk)
      .def_readonly("failures", &P::failures)
      .def_readonly("allowed", &P::allowed)
      .def_readonly("p_failure", &P::p_failure)
      .def_readonly("p_failure_upper", &P::p_failure_upper)
      .def_readonly("failure_reasons", &P::failure_reasons)
      .def_readonly("reward", &P::reward)
      .def_readonly("reward_collected", &P::reward_collected)
      .def_readonly("soc_end", &P::soc_end)
      .def_readonly("max_motor_temp_c", &P::max_motor_temp_c)
      .def_readonly("duration_s", &P::duration_s)
      .def_readonly("energy_index_end", &P::energy_index_end)
      .def_readonly("health_index_end", &P::health_index_end)
      .def_readonly("margin", &P::margin)
      .def_readonly("failure_time_s", &P::failure_time_s)
      .def_readonly("wall_s", &P::wall_s)
      .def_readonly("threads", &P::threads)
      .def_readonly("within_risk", &P::within_risk)
      .def(
          "to_json", [](const P& p, int indent) { return api::toJson(p, indent); }, py::arg("indent") = 2,
          "The JSON object `pdm predict --json` prints.");
}

void bindBattery(py::module_& m) {
  using B = api::BatteryReport;
  py::class_<B>(
      m, "BatteryReport", py::dynamic_attr(),
      "A discharge (`pdm battery`): .curve a dict of numpy arrays t_s, voltage_v, soc; with samples, "
      ".eod_s is a pdm.Summary.")
      .def_readonly("reached_eod", &B::reached_eod)
      .def_property_readonly("eod_s",
                             [](const B& b) -> py::object {
                               if (b.samples > 0)
                                 return b.eod_summary ? py::cast(*b.eod_summary) : py::none();
                               return b.eod_s ? py::cast(*b.eod_s) : py::none();
                             })
      .def_readonly("samples", &B::samples)
      .def_readonly("seed", &B::seed)
      .def_readonly("not_reached", &B::not_reached)
      .def(
          "to_json", [](const B& b, int indent) { return api::toJson(b, indent); }, py::arg("indent") = 2,
          "The JSON object `pdm battery --json` prints.");
}

py::object withNoReturn(py::object out, const std::optional<api::PointOfNoReturn>& p) {
  out.attr("point_of_no_return") = p ? noReturnObject(*p) : py::none();
  return out;
}

}  // namespace

void bindPredict(py::module_& m) {
  bindSummary(m);
  bindPrediction(m);
  bindBattery(m);
  m.def(
      "predict",
      [](const api::Scenario& scenario, std::optional<std::vector<int>> route, std::optional<int> samples,
         std::optional<std::uint64_t> seed, std::string method, int threads, std::optional<double> risk,
         bool curves, bool no_return, const Cancel* cancel) {
        api::PredictRequest r;
        r.scenario = scenario;
        r.route = route.value_or(std::vector<int>{});
        r.samples = samples;
        r.seed = seed;
        r.method = std::move(method);
        r.threads = threads;
        r.risk = risk;
        r.curves = curves;
        r.no_return = no_return;
        api::Prediction p = runInterruptible(
            [&r](std::stop_token stop) {
              r.stop = stop;
              return api::predict(r);
            },
            cancel);
        api::Table table = std::move(p.curves);
        const std::optional<api::PointOfNoReturn> no_return_point = p.point_of_no_return;
        py::object out = py::cast(std::move(p));
        out.attr("curves") = curves ? py::object(tableToDict(std::move(table))) : py::object(py::none());
        return withNoReturn(out, no_return_point);
      },
      py::arg("scenario"), py::arg("route") = py::none(), py::arg("samples") = py::none(),
      py::arg("seed") = py::none(), py::arg("method") = "mc", py::arg("threads") = 0,
      py::arg("risk") = py::none(), py::arg("curves") = false, py::arg("no_return") = false,
      py::arg("cancel") = nullptr,
      "Predicts a route under the scenario's uncertainty as `pdm predict` (route None: the initial route "
      "from "
      "take-off).");
  m.def(
      "battery",
      [](double current_a, double dt_s, py::object params, std::optional<double> initial_soc,
         std::optional<int> samples, std::optional<double> soc_sigma, std::uint64_t seed) {
        api::BatteryRequest r;
        r.current_a = current_a;
        r.dt_s = dt_s;
        if (py::isinstance<py::str>(params)) {  // a --params FILE: a JSON object of numbers
          py::object file = py::module_::import("builtins").attr("open")(params);
          params = py::module_::import("json").attr("load")(file);
          file.attr("close")();
        }
        if (!params.is_none()) r.params = params.cast<std::map<std::string, double>>();
        r.initial_soc = initial_soc;
        r.samples = samples;
        r.soc_sigma = soc_sigma;
        r.seed = seed;
        api::BatteryReport b = runInterruptible([&r](std::stop_token) { return api::battery(r); }, nullptr);
        api::Table table = std::move(b.curve);
        py::object out = py::cast(std::move(b));
        out.attr("curve") = tableToDict(std::move(table));
        return out;
      },
      py::arg("current_a"), py::arg("dt_s") = 1.0, py::arg("params") = py::none(),
      py::arg("initial_soc") = py::none(), py::arg("samples") = py::none(), py::arg("soc_sigma") = py::none(),
      py::arg("seed") = 1,
      "A constant-current discharge to end of discharge as `pdm battery`; params: a dict of battery "
      "parameters "
      "(or a JSON file's path) laid over the default cell.");
}

}  // namespace pdm::python
