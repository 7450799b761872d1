// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The one way to cancel long work and to hear how far it got (planners, predictors, the cell fit, the
// campaign): a stop token and a progress sink, shared by every copy. A cheap copyable handle; requestStop()
// from any thread (a Cancel button, a std::stop_token) is seen by every copy; report() may be called from
// any thread and reaches the sink serialised (one call at a time, in the order the reports took the lock).
// The work polls stopRequested() and returns what it has; it never throws for a stop.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string_view>

namespace pdm {

class WorkControl {
 public:
  // Units of work done of `total` (samples, flights, iterations), and optional text; called serialised.
  using ProgressFunction = std::function<void(long done, long total, std::string_view text)>;

  WorkControl();  // a fresh token, no sink
  explicit WorkControl(ProgressFunction progress);

  // The same token with another sink (or none): cancel one, cancel both.
  [[nodiscard]] WorkControl withProgress(ProgressFunction progress) const;

  void requestStop() const { stop_->store(true, std::memory_order_relaxed); }
  [[nodiscard]] bool stopRequested() const { return stop_->load(std::memory_order_relaxed); }
  // Whether both share one token.
  [[nodiscard]] bool sharesTokenWith(const WorkControl& other) const { return stop_ == other.stop_; }

  [[nodiscard]] bool hasProgress() const { return static_cast<bool>(sink_->progress); }
  void report(long done, long total, std::string_view text = {}) const;

 private:
  struct Sink {
    std::mutex mutex;
    ProgressFunction progress;
  };
  std::shared_ptr<std::atomic<bool>> stop_;
  std::shared_ptr<Sink> sink_;
};

}  // namespace pdm
