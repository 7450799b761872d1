// SPDX-License-Identifier: GPL-3.0-or-later
#include "parallel/work_control.h"

#include <utility>

namespace pdm {

WorkControl::WorkControl() : WorkControl(ProgressFunction{}) {}

WorkControl::WorkControl(ProgressFunction progress)
    : stop_(std::make_shared<std::atomic<bool>>(false)), sink_(std::make_shared<Sink>()) {
  sink_->progress = std::move(progress);
}

WorkControl WorkControl::withProgress(ProgressFunction progress) const {
  WorkControl c(std::move(progress));
  c.stop_ = stop_;
  return c;
}

void WorkControl::report(long done, long total, std::string_view text) const {
  if (!sink_->progress) return;
  const std::lock_guard lock(sink_->mutex);
  sink_->progress(done, total, text);
}

}  // namespace pdm
