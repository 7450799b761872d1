// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Long work from Python: it runs on the calling thread with the GIL released (other Python threads run
// meanwhile), and Ctrl-C cancels it. Python's own SIGINT handler only marks the signal and writes its number
// to the signal module's wakeup fd; during the work that fd is a pipe of ours, watched by one process-wide
// thread that turns a byte on it into a stop request on the work's stop source (the core's requestStop()).
// Once the work has returned, the marked signal runs its Python handler (KeyboardInterrupt), which wins over
// the work's result. Ctrl-C reaches only the main thread; from other threads, pass a pdm.Cancel. No thread is
// started or woken per call, so the layer adds microseconds, not a scheduler's time slice.
#include <pybind11/pybind11.h>

#include <exception>
#include <optional>
#include <stop_token>
#include <utility>

namespace pdm::python {

// pdm.Cancel: a flag a script sets from any thread to stop the work it was passed to.
struct Cancel {
  std::stop_source source;
  void request() { source.request_stop(); }
  [[nodiscard]] bool requested() const { return source.stop_requested(); }
};

// While it lives (on the main thread, with the GIL held at construction and destruction), a signal that
// Python's handler marks stops `source`. On other threads it does nothing.
class SignalStop {
 public:
  explicit SignalStop(std::stop_source& source);
  ~SignalStop();
  SignalStop(const SignalStop&) = delete;
  SignalStop& operator=(const SignalStop&) = delete;

 private:
  std::stop_source* source_ = nullptr;
  pybind11::object old_fd_;
};

// Runs work(token) as described above; `cancel` (may be null) also stops it.
template <typename Work>
auto runInterruptible(Work&& work, const Cancel* cancel) -> decltype(work(std::stop_token())) {
  namespace py = pybind11;
  using Result = decltype(work(std::stop_token()));
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // a Ctrl-C before the work began
  std::stop_source source;
  std::optional<std::stop_callback<std::function<void()>>> forward;
  if (cancel) forward.emplace(cancel->source.get_token(), [&source] { source.request_stop(); });
  std::optional<Result> result;
  std::exception_ptr error;
  {
    const SignalStop signals(source);
    py::gil_scoped_release release;
    try {
      result.emplace(work(source.get_token()));
    } catch (...) {
      error = std::current_exception();
    }
  }
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // KeyboardInterrupt wins over the outcome
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

}  // namespace pdm::python
