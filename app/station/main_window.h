// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The station's main window: map, curves, the Fly mode, the vehicle and the battery as tabs, docks for the waypoint table, the faults, the planner
// and the candidates, menus, toolbar and status bar. Wiring only: the document, the edit, file, autosave
// controllers and the presenter do the work. Owns all of them; GUI thread only.
#include <QMainWindow>
#include <memory>

#include "document.h"
#include "station_settings.h"

class QLabel;
class QTabWidget;
class QTableView;

namespace pdm::gui {
class CandidateList;
class CurvePanel;
class FaultPanel;
class LegTable;
class MapView;
class PlannerPanel;
class UncertaintyPanel;
class WaypointTableModel;
}  // namespace pdm::gui

namespace pdm::station {

class AutosaveManager;
class BatteryPage;
class FlyView;
class EditController;
class FenceTools;
class FileController;
class MissionPresenter;
class RecentFiles;
class RouteExportController;
struct StationActions;
class VehiclePage;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  struct Options {
    bool interactive = true;  // dialogs, saved window state, autosave and crash recovery
  };
  enum Tab { kMapTab = 0, kCurvesTab = 1, kFlyTab = 2, kVehicleTab = 3, kBatteryTab = 4 };

  explicit MainWindow(const Options& options);
  ~MainWindow() override;

  // Offers to recover a crashed session's changes; true when one was restored.
  bool offerRecovery();

  [[nodiscard]] Document* document() { return &doc_; }
  [[nodiscard]] FileController* files() { return files_.get(); }
  [[nodiscard]] EditController* edits() { return edits_.get(); }
  [[nodiscard]] MissionPresenter* presenter() { return presenter_.get(); }
  [[nodiscard]] RouteExportController* routeExport() { return route_export_.get(); }
  [[nodiscard]] StationActions* actions() { return actions_.get(); }
  [[nodiscard]] RecentFiles* recentFiles() { return recent_.get(); }
  [[nodiscard]] gui::MapView* mapView() const { return map_; }
  [[nodiscard]] gui::CurvePanel* curvePanel() const { return curves_; }
  [[nodiscard]] gui::PlannerPanel* plannerPanel() const { return planner_; }
  [[nodiscard]] gui::CandidateList* candidateList() const { return candidates_; }
  [[nodiscard]] gui::LegTable* legTable() const { return legs_; }
  [[nodiscard]] gui::UncertaintyPanel* uncertaintyPanel() const { return uncertainty_; }
  [[nodiscard]] QTableView* waypointTable() const { return table_; }
  [[nodiscard]] FlyView* flyView() const { return fly_; }
  [[nodiscard]] VehiclePage* vehiclePage() const { return vehicle_; }
  [[nodiscard]] BatteryPage* batteryPage() const { return battery_; }
  [[nodiscard]] FenceTools* fenceTools() const { return fence_tools_.get(); }
  void showTab(Tab tab);
  void applySettings(const StationSettings& settings);
  [[nodiscard]] const StationSettings& settings() const { return settings_; }

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildViews();
  void buildDocks();
  void buildMenus();
  void connectIntents();
  void connectActions();
  void editSettings();
  void setTracksShown(bool shown);
  void setFlyLayout(bool fly);
  void updateTitle();
  // A kinematic scenario (an orienteering instance) has no aircraft: the waypoint table hides altitude,
  // airspeed and bank, and the fault and uncertainty panels are disabled; any other scenario shows them.
  void adaptToVehicle();
  void showStatus(const QString& text, int timeout_ms = 6000);

  Options options_;
  Document doc_;
  StationSettings settings_;
  std::unique_ptr<StationActions> actions_;
  std::unique_ptr<RecentFiles> recent_;
  std::unique_ptr<FileController> files_;
  std::unique_ptr<EditController> edits_;
  std::unique_ptr<AutosaveManager> autosave_;

  QTabWidget* tabs_ = nullptr;
  gui::MapView* map_ = nullptr;
  gui::CurvePanel* curves_ = nullptr;
  FlyView* fly_ = nullptr;  // the Fly mode's tab
  VehiclePage* vehicle_ = nullptr;
  BatteryPage* battery_ = nullptr;
  QTableView* table_ = nullptr;
  gui::WaypointTableModel* table_model_ = nullptr;
  gui::FaultPanel* faults_ = nullptr;
  gui::PlannerPanel* planner_ = nullptr;
  gui::CandidateList* candidates_ = nullptr;
  gui::LegTable* legs_ = nullptr;
  gui::UncertaintyPanel* uncertainty_ = nullptr;
  QLabel* cursor_label_ = nullptr;
  QString cursor_xy_text_;  // the local part of the cursor label
  QByteArray planning_state_;  // the docks as they were before the Fly tab hid them
  bool fly_layout_ = false;
  std::unique_ptr<MissionPresenter> presenter_;  // after the views it drives
  std::unique_ptr<RouteExportController> route_export_;
  std::unique_ptr<FenceTools> fence_tools_;  // the Fence menu: the map's fence tool and its undo commands
};

}  // namespace pdm::station
