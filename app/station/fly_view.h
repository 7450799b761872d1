// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Fly mode's tab: the controls and event timeline (FlyPanel), a map of the replay (the aircraft at its
// telemetry position, the track flown so far, the route DM wants flown now starting where it was decided,
// the routes it superseded) and the observed telemetry (battery voltage, motor and battery temperatures)
// over the 5-95 % bands DM stored for each route when it chose it, each band shown from its decision on.
// Only what happened by the replay time is shown; before the first flight, the mission itself (waypoints,
// home, the initial route it would set off on). The flight runs in the FlyController, off the GUI thread;
// plots are redrawn at most every kPlotRefreshMs while playing. GUI thread only; reads the document.
#include <QTimer>
#include <QWidget>
#include <memory>

#include "document.h"
#include "map_scene.h"

namespace pdm::gui {
class FlyPanel;
class MapView;
class TimeSeriesPlot;
}  // namespace pdm::gui

namespace pdm::station {

class FlyController;

class FlyView : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kPlotRefreshMs = 200;

  explicit FlyView(Document* doc, QWidget* parent = nullptr);
  ~FlyView() override;

  [[nodiscard]] FlyController* controller() const { return controller_.get(); }
  [[nodiscard]] gui::FlyPanel* panel() const { return panel_; }
  [[nodiscard]] gui::MapView* mapView() const { return map_; }
  [[nodiscard]] gui::TimeSeriesPlot* voltagePlot() const { return voltage_; }
  [[nodiscard]] gui::TimeSeriesPlot* temperaturePlot() const { return temps_; }
  // Flies the document's mission with `seed` (off the GUI thread), or on this thread with flyNow.
  void fly(std::uint64_t seed);
  bool flyNow(std::uint64_t seed);
  // Brings map and plots to the replay time now (the plots are otherwise coalesced).
  void refreshNow();

 private:
  void showMission();  // before any flight: the document's waypoints, home and initial route
  void showFlight();
  void showTime(double t_s);
  void updateMap(double t_s);
  void updatePlots(double t_s);

  Document* doc_;
  std::unique_ptr<FlyController> controller_;
  gui::FlyPanel* panel_ = nullptr;
  gui::MapView* map_ = nullptr;
  gui::TimeSeriesPlot* voltage_ = nullptr;
  gui::TimeSeriesPlot* temps_ = nullptr;
  Scenario flown_;      // the mission as it was when flown (the document may have changed since)
  Scenario requested_;  // the mission of the flight being computed (flown_ once it is ready)
  gui::MapScene base_;  // its waypoints, home and initial route
  QTimer plot_timer_;
  double plotted_t_s_ = -1.0;
};

}  // namespace pdm::station
