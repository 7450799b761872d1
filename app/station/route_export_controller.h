// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// File > Export route: writes the route chosen in the candidate list (ids after the fault, ending at home)
// with core io/route_export, in the format the file name's extension says (docs/formats.md#route-files-in-the-station-file-menu), with the
// simulator's predictions at each waypoint for the CSV. A route predicted to fail is written with a warning,
// as `pdm export` does. exportRoute(path) is the dialog-free part the action and the tests call; with
// interactive off no dialog is shown. GUI thread only; owns nothing.
#include <QObject>
#include <QString>

#include "io/route_export.h"

class QWidget;

namespace pdm::station {

class MissionPresenter;

class RouteExportController : public QObject {
  Q_OBJECT

 public:
  struct Outcome {
    bool written = false;
    QString error;    // why nothing was written
    QString warning;  // written, but the simulator predicts the route to fail
  };

  RouteExportController(MissionPresenter* presenter, QWidget* dialog_parent, QObject* parent = nullptr);

  void setInteractive(bool interactive) { interactive_ = interactive; }
  // The mission's file: the dialog first proposes "<its name>-route" beside it.
  void setMissionPath(const QString& path) { mission_path_ = path; }
  // How exported .plan / .waypoints missions end (return-to-launch or land) and which autopilot they name.
  void setMissionEnd(bool land, Firmware firmware) {
    land_ = land;
    firmware_ = firmware;
  }
  [[nodiscard]] bool canExport() const;
  // The QFileDialog filter of every format, one per ";;" entry, .plan first.
  [[nodiscard]] static QString fileFilter();

 public slots:
  // Asks for a file name (the filter picks the extension when the name has none), then exportRoute().
  bool exportChosenRoute();
  Outcome exportRoute(const QString& path);

 signals:
  void availabilityChanged(bool can_export);
  void message(const QString& text);

 private:
  MissionPresenter* presenter_;
  QWidget* dialog_parent_;
  bool interactive_ = true;
  QString last_directory_;
  QString mission_path_;
  bool land_ = false;
  Firmware firmware_ = Firmware::ArduPilot;
};

}  // namespace pdm::station
