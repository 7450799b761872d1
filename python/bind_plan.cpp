// SPDX-License-Identifier: GPL-3.0-or-later
// pdm.plan and its report: the attributes are the keys of `pdm plan --json`, plus the ranked candidates.
#include <pybind11/stl.h>

#include "bindings.h"
#include "interruptible.h"
#include "pdm/pdm.h"

namespace pdm::python {

namespace py = pybind11;

namespace {

template <typename T>
py::object orNone(const std::optional<T>& v) {
  return v ? py::cast(*v) : py::none();
}

py::object riskField(const api::PlanReport& r, py::object (*field)(const api::RiskSummary&)) {
  return r.risk ? field(*r.risk) : py::none();
}

void bindCandidate(py::module_& m) {
  py::class_<api::Candidate>(m, "Candidate", "One route the planner found, with its predicted outcome.")
      .def_readonly("route", &api::Candidate::route)
      .def_readonly("feasible", &api::Candidate::feasible)
      .def_property_readonly(
          "failure",
          [](const api::Candidate& c) { return c.failure.empty() ? py::none() : py::cast(c.failure); })
      .def_readonly("failure_time_s", &api::Candidate::failure_time_s)
      .def_readonly("reward", &api::Candidate::reward)
      .def_readonly("energy_cost", &api::Candidate::energy_cost)
      .def_readonly("health_cost", &api::Candidate::health_cost)
      .def_readonly("energy_index_end", &api::Candidate::energy_index_end)
      .def_readonly("health_index_end", &api::Candidate::health_index_end)
      .def_readonly("max_motor_temp_c", &api::Candidate::max_motor_temp_c)
      .def_readonly("duration_s", &api::Candidate::duration_s)
      .def_readonly("margin", &api::Candidate::margin)
      .def_readonly("samples", &api::Candidate::samples)
      .def_readonly("failures", &api::Candidate::failures)
      .def("__repr__", [](const api::Candidate& c) {
        std::string ids;
        for (int id : c.route) ids += (ids.empty() ? "" : ",") + std::to_string(id);
        return "<pdm.Candidate " + ids + " reward " + py::str(py::float_(c.reward)).cast<std::string>() + ">";
      });
}

void bindProgress(py::module_& m) {
  using P = api::PlanProgress;
  py::class_<P>(m, "PlanProgress", "What a running planner reports to plan(progress=...).")
      .def_readonly("iteration", &P::iteration)
      .def_readonly("calls", &P::calls)
      .def_readonly("legs", &P::legs)
      .def_readonly("elapsed_s", &P::elapsed_s)
      .def_readonly("fraction", &P::fraction)
      .def_readonly("has_solution", &P::has_solution)
      .def_readonly("best_reward", &P::best_reward)
      .def_readonly("best_route", &P::best_route);
}

void bindReport(py::module_& m) {
  using R = api::PlanReport;
  py::class_<R>(m, "PlanReport", "What plan() found; the attributes are the keys of `pdm plan --json`.")
      .def_readonly("planner", &R::planner)
      .def_property_readonly("status", [](const R& r) { return api::planStatusName(r.status); })
      .def_property_readonly("termination", [](const R& r) { return api::terminationName(r.termination); })
      .def_readonly("has_solution", &R::has_solution)
      .def_readonly("route", &R::route)
      .def_readonly("reward", &R::reward)
      .def_readonly("visited", &R::visited)
      .def_readonly("best", &R::best)
      .def_readonly("candidates", &R::candidates)
      .def_readonly("calls", &R::calls)
      .def_readonly("calls_unique", &R::calls_unique)
      .def_readonly("legs", &R::legs)
      .def_readonly("legs_uncached", &R::legs_uncached)
      .def_readonly("integrator_steps", &R::integrator_steps)
      .def_readonly("iterations", &R::iterations)
      .def_readonly("wall_s", &R::wall_s)
      .def_property_readonly(
          "energy_index_end",
          [](const R& r) { return r.best ? py::cast(r.best->energy_index_end) : py::none(); })
      .def_property_readonly(
          "health_index_end",
          [](const R& r) { return r.best ? py::cast(r.best->health_index_end) : py::none(); })
      .def_property_readonly("history",
                             [](const R& r) {
                               py::list out;
                               for (const api::AnytimePoint& p : r.history)
                                 out.append(py::dict(py::arg("calls") = p.calls, py::arg("legs") = p.legs,
                                                     py::arg("elapsed_s") = p.elapsed_s,
                                                     py::arg("best_reward") = p.best_reward));
                               return out;
                             })
      .def_property_readonly(
          "risk",
          [](const R& r) { return riskField(r, [](const api::RiskSummary& s) { return py::cast(s.risk); }); })
      .def_property_readonly("samples",
                             [](const R& r) {
                               return riskField(
                                   r, [](const api::RiskSummary& s) { return py::cast(s.samples); });
                             })
      .def_property_readonly(
          "seed",
          [](const R& r) { return riskField(r, [](const api::RiskSummary& s) { return py::cast(s.seed); }); })
      .def_property_readonly("allowed",
                             [](const R& r) {
                               return riskField(
                                   r, [](const api::RiskSummary& s) { return py::cast(s.allowed); });
                             })
      .def_property_readonly("failures",
                             [](const R& r) {
                               return riskField(r,
                                                [](const api::RiskSummary& s) { return orNone(s.failures); });
                             })
      .def_property_readonly("p_failure",
                             [](const R& r) {
                               return riskField(
                                   r, [](const api::RiskSummary& s) { return orNone(s.p_failure); });
                             })
      .def_property_readonly("eval",
                             [](const R& r) -> py::object {
                               if (!r.eval) return py::none();
                               return py::dict(py::arg("samples") = r.eval->samples,
                                               py::arg("failures") = r.eval->failures,
                                               py::arg("p_failure") = r.eval->p_failure,
                                               py::arg("p_failure_upper") = r.eval->p_failure_upper);
                             })
      .def_readonly("warnings", &R::warnings)
      .def("summary", &R::summary, "One line: the status, what stopped it, the route and the counts.")
      .def(
          "to_json", [](const R& r, int indent) { return api::toJson(r, indent); }, py::arg("indent") = 2,
          "The JSON object `pdm plan --json` prints.")
      .def("__repr__", [](const R& r) { return "<pdm.PlanReport " + r.summary() + ">"; });
}

}  // namespace

void bindPlan(py::module_& m) {
  bindCandidate(m);
  bindProgress(m);
  bindReport(m);
  m.def(
      "plan",
      [](const api::Scenario& scenario, std::optional<std::string> planner, std::optional<double> time_limit,
         std::optional<py::dict> params, std::optional<double> risk, std::optional<int> samples,
         std::optional<std::uint64_t> seed, int threads, std::optional<long> max_calls,
         std::optional<long> max_legs, std::optional<int> eval_samples, const Cancel* cancel,
         std::optional<py::function> progress) {
        api::PlanRequest r;
        r.scenario = scenario;
        r.planner = planner.value_or("");
        r.time_limit_s = time_limit;
        if (params) r.params = paramText(*params);
        r.risk = risk;
        r.samples = samples;
        r.seed = seed;
        r.threads = threads;
        r.max_calls = max_calls;
        r.max_legs = max_legs;
        r.eval_samples = eval_samples;
        // The callback runs on the planner's thread: it takes the GIL; an exception in it stops the search
        // and is raised once plan() returns.
        std::exception_ptr callback_error;
        if (progress)
          r.progress = [f = *progress, &callback_error](const api::PlanProgress& p) {
            py::gil_scoped_acquire gil;
            try {
              const py::object go_on = f(p);
              return go_on.is_none() || PyObject_IsTrue(go_on.ptr()) == 1;
            } catch (...) {
              if (!callback_error) callback_error = std::current_exception();
              return false;
            }
          };
        api::PlanReport report = runInterruptible(
            [&r](std::stop_token stop) {
              r.stop = stop;
              return api::plan(r);
            },
            cancel);
        if (callback_error) std::rethrow_exception(callback_error);
        return report;
      },
      py::arg("scenario"), py::arg("planner") = py::none(), py::arg("time_limit") = py::none(),
      py::arg("params") = py::none(), py::arg("risk") = py::none(), py::arg("samples") = py::none(),
      py::arg("seed") = py::none(), py::arg("threads") = 0, py::arg("max_calls") = py::none(),
      py::arg("max_legs") = py::none(), py::arg("eval_samples") = py::none(), py::arg("cancel") = nullptr,
      py::arg("progress") = py::none(),
      "Replans the mission as `pdm plan` does; Ctrl-C or cancel.request() stops it. params: a dict NAME -> "
      "value "
      "of the planner's parameters (pdm.planners()); progress: called with a pdm.PlanProgress now and then, "
      "returning False stops the search.");
}

}  // namespace pdm::python
