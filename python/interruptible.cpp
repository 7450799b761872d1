// SPDX-License-Identifier: GPL-3.0-or-later
#include "interruptible.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <mutex>
#include <thread>

namespace pdm::python {
namespace {

namespace py = pybind11;

// The pipe Python's signal handler writes to while work runs, and the thread that reads it. Created once and
// never destroyed: the detached thread may outlive the interpreter's shutdown, blocked in poll().
class Watcher {
 public:
  static Watcher& instance() {
    static Watcher* w = new Watcher();
    return *w;
  }
  [[nodiscard]] int writeFd() const { return fds_[1]; }
  [[nodiscard]] bool ok() const { return fds_[0] >= 0; }
  void watch(std::stop_source* source, int forward_fd) {
    std::lock_guard lock(mutex_);
    source_ = source;
    forward_fd_ = forward_fd;
  }

 private:
  Watcher() {
    if (::pipe2(fds_, O_NONBLOCK | O_CLOEXEC) != 0) {
      fds_[0] = fds_[1] = -1;
      return;
    }
    std::thread([this] { run(); }).detach();
  }
  void run() {
    for (;;) {
      pollfd p{fds_[0], POLLIN, 0};
      if (::poll(&p, 1, -1) <= 0) continue;
      unsigned char bytes[64];
      const ssize_t n = ::read(fds_[0], bytes, sizeof bytes);
      if (n <= 0) continue;
      std::lock_guard lock(mutex_);
      if (source_) source_->request_stop();
      if (forward_fd_ >= 0) (void)!::write(forward_fd_, bytes, static_cast<std::size_t>(n));  // asyncio & co
    }
  }

  int fds_[2] = {-1, -1};
  std::mutex mutex_;
  std::stop_source* source_ = nullptr;
  int forward_fd_ = -1;
};

bool onMainThread() {
  py::module_ threading = py::module_::import("threading");
  const py::object main_ident = threading.attr("main_thread")().attr("ident");
  const py::object ident = threading.attr("get_ident")();
  return main_ident.equal(ident);
}

}  // namespace

SignalStop::SignalStop(std::stop_source& source) {
  Watcher& w = Watcher::instance();
  if (!w.ok() || !onMainThread()) return;
  py::module_ signal = py::module_::import("signal");
  old_fd_ = signal.attr("set_wakeup_fd")(w.writeFd(), py::arg("warn_on_full_buffer") = false);
  source_ = &source;
  w.watch(source_, old_fd_.cast<int>());
}

SignalStop::~SignalStop() {
  if (!source_) return;
  Watcher::instance().watch(nullptr, -1);
  try {
    py::module_::import("signal").attr("set_wakeup_fd")(old_fd_);
  } catch (py::error_already_set&) {  // never on the main thread with a valid fd; nothing to restore else
  }
}

}  // namespace pdm::python
