// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The plot widget needs a QApplication; the command line has none, so each drawing makes one on the
// offscreen platform for its own duration (or uses the one that exists). Destroyed before exit, Qt (and
// fontconfig under it) releases everything, which the leak sanitizer checks. Figure code only
// (PDM_HAVE_FIGURES); one per drawing call, on the main thread.
#include <QApplication>
#include <optional>

namespace pdm::cli {

class OffscreenApplication {
 public:
  OffscreenApplication() {
    if (QCoreApplication::instance()) return;
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    app_.emplace(argc_, argv_);
  }

 private:
  int argc_ = 1;  // QApplication keeps references to these, so they are declared before it
  char name_[4] = "pdm";
  char* argv_[2] = {name_, nullptr};
  std::optional<QApplication> app_;
};

}  // namespace pdm::cli
