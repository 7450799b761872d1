// SPDX-License-Identifier: GPL-3.0-or-later
#include "main_window.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QToolBar>

#include "about_dialog.h"
#include "autosave_manager.h"
#include "battery_page.h"
#include "candidate_list.h"
#include "curve_panel.h"
#include "edit_controller.h"
#include "fault_panel.h"
#include "fence_tools.h"
#include "file_controller.h"
#include "fly_view.h"
#include "io/scenario_io.h"
#include "leg_table.h"
#include "map_view.h"
#include "mission_presenter.h"
#include "planner_panel.h"
#include "planning/planner_registry.h"
#include "recent_files.h"
#include "route_export_controller.h"
#include "settings_dialog.h"
#include "station_actions.h"
#include "uncertainty_panel.h"
#include "vehicle_page.h"
#include "waypoint_field.h"
#include "waypoint_table_model.h"

namespace pdm::station {

MainWindow::MainWindow(const Options& options) : options_(options) {
  setWindowIcon(QIcon(":/icons/pdm-station.svg"));
  setObjectName("mainWindow");
  actions_ = std::make_unique<StationActions>(this, doc_.undoStack());
  recent_ = std::make_unique<RecentFiles>();
  // Offscreen runs leave the user's recent files and preferences alone.
  files_ = std::make_unique<FileController>(&doc_, options_.interactive ? recent_.get() : nullptr, this);
  files_->setInteractive(options_.interactive);
  edits_ = std::make_unique<EditController>(&doc_);
  if (options_.interactive) autosave_ = std::make_unique<AutosaveManager>(&doc_);

  buildViews();
  buildDocks();
  presenter_ = std::make_unique<MissionPresenter>(
      &doc_, MissionPresenter::Views{map_, table_model_, faults_, planner_, candidates_, curves_, legs_, uncertainty_});
  route_export_ = std::make_unique<RouteExportController>(presenter_.get(), this);
  connect(&doc_, &Document::filePathChanged, route_export_.get(), &RouteExportController::setMissionPath);
  route_export_->setInteractive(options_.interactive);
  buildMenus();
  connectIntents();
  connectActions();

  QSettings settings;
  applySettings(options_.interactive ? StationSettings::load(settings) : StationSettings{});
  planner_->setCurrentPlanner(settings_.default_planner);
  if (options_.interactive) {
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
  }
  if (size().width() < 1400) resize(1400, 900);
  updateTitle();
  showStatus(tr("Ready"));
}

MainWindow::~MainWindow() = default;

void MainWindow::buildViews() {
  map_ = new gui::MapView(this);
  map_->setObjectName("mapView");
  curves_ = new gui::CurvePanel(this);
  curves_->setObjectName("curvePanel");
  tabs_ = new QTabWidget(this);
  tabs_->setObjectName("viewTabs");
  tabs_->addTab(map_, tr("Map"));
  tabs_->addTab(curves_, tr("Curves"));
  fly_ = new FlyView(&doc_, this);
  fly_->setObjectName("flyView");
  tabs_->addTab(fly_, tr("Fly"));
  vehicle_ = new VehiclePage(&doc_, this);
  vehicle_->setObjectName("vehiclePage");
  vehicle_->setInteractive(options_.interactive);
  tabs_->addTab(vehicle_, tr("Vehicle"));
  battery_ = new BatteryPage(&doc_, this);
  battery_->setObjectName("batteryPage");
  battery_->setInteractive(options_.interactive);
  tabs_->addTab(battery_, tr("Battery"));
  tabs_->setTabToolTip(kMapTab, tr("Waypoints, routes and the fault in the local frame (Ctrl+1)"));
  tabs_->setTabToolTip(kCurvesTab, tr("Predicted curves of the selected candidates (Ctrl+2)"));
  tabs_->setTabToolTip(kFlyTab, tr("Rehearse the mission: DX, DM and replanning in simulation, replayed (Ctrl+3)"));
  tabs_->setTabToolTip(kVehicleTab, tr("The mission's vehicle: every parameter with its unit and source"));
  tabs_->setTabToolTip(kBatteryTab, tr("Fit the cell from measured discharges, forecast its aging, set the pack's health"));
  setCentralWidget(tabs_);
  // The Fly, Vehicle and Battery tabs need the window's width; the planning docks come back elsewhere.
  connect(tabs_, &QTabWidget::currentChanged, this,
          [this](int index) { setFlyLayout(index == kFlyTab || index == kVehicleTab || index == kBatteryTab); });

  table_model_ = new gui::WaypointTableModel(this);
  table_ = new QTableView(this);
  table_->setObjectName("waypointTable");
  table_->setModel(table_model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(22);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setToolTip(tr("Double-click a cell to edit it; every change can be undone (Ctrl+Z)"));
  faults_ = new gui::FaultPanel(this);
  faults_->setObjectName("faultPanel");
  planner_ = new gui::PlannerPanel(this);
  planner_->setObjectName("plannerPanel");
  planner_->setPlanners(makePlannerRegistry());
  candidates_ = new gui::CandidateList(this);
  candidates_->setObjectName("candidateList");
  legs_ = new gui::LegTable(this);
  legs_->setObjectName("legTable");
  uncertainty_ = new gui::UncertaintyPanel(this);
  uncertainty_->setObjectName("uncertaintyPanel");

  cursor_label_ = new QLabel(this);
  cursor_label_->setObjectName("cursorPosition");
  cursor_label_->setMinimumWidth(380);
  statusBar()->addPermanentWidget(cursor_label_);
}

void MainWindow::buildDocks() {
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  auto dock = [this](const QString& title, const QString& name, QWidget* content, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(content);
    addDockWidget(area, d);
    return d;
  };
  QDockWidget* waypoints = dock(tr("Waypoints"), "waypointsDock", table_, Qt::LeftDockWidgetArea);
  QDockWidget* faults = dock(tr("Faults"), "faultsDock", faults_, Qt::LeftDockWidgetArea);
  QDockWidget* uncertainty = dock(tr("Uncertainty"), "uncertaintyDock", uncertainty_, Qt::LeftDockWidgetArea);
  QDockWidget* planner = dock(tr("Planner"), "plannerDock", planner_, Qt::RightDockWidgetArea);
  QDockWidget* candidates = dock(tr("Candidates"), "candidatesDock", candidates_, Qt::BottomDockWidgetArea);
  // Beside the candidates, so that a route and its legs are read together: the bottom row spans the window.
  QDockWidget* legs = dock(tr("Legs"), "legsDock", legs_, Qt::BottomDockWidgetArea);
  splitDockWidget(waypoints, faults, Qt::Vertical);
  // The fault and what is uncertain about it are read together: one tab each.
  tabifyDockWidget(faults, uncertainty);
  faults->raise();
  splitDockWidget(candidates, legs, Qt::Horizontal);
  resizeDocks({waypoints, planner}, {440, 320}, Qt::Horizontal);
  resizeDocks({candidates, legs}, {930, 470}, Qt::Horizontal);  // the candidates have the more columns
  resizeDocks({waypoints, faults}, {420, 300}, Qt::Vertical);
  resizeDocks({candidates}, {220}, Qt::Vertical);
  setCorner(Qt::BottomLeftCorner, Qt::BottomDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
}

void MainWindow::buildMenus() {
  StationActions& a = *actions_;
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addActions({a.new_file, a.open});
  QMenu* recent = file->addMenu(tr("Open &Recent"));
  recent_->attachMenu(recent);
  file->addActions({a.save, a.save_as});
  file->addSeparator();
  file->addActions({a.import_mission, a.export_route});
  file->addSeparator();
  file->addAction(a.quit);
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addActions({a.undo, a.redo});
  edit->addSeparator();
  edit->addActions({a.add_waypoint, a.remove_waypoint});
  edit->addSeparator();
  edit->addAction(a.settings);
  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addActions({a.show_map, a.show_curves, a.show_fly});
  view->addSeparator();
  view->addActions({a.fit_map, a.zoom_in, a.zoom_out, a.show_tracks});
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
  fence_tools_ = std::make_unique<FenceTools>(&doc_, map_, this);
  fence_tools_->install(menuBar()->addMenu(tr("Fen&ce")), nullptr);
  QMenu* plan = menuBar()->addMenu(tr("&Plan"));
  plan->addActions({a.run, a.cancel});
  menuBar()->addMenu(tr("&Help"))->addAction(a.about);

  QToolBar* bar = addToolBar(tr("Main"));
  bar->setObjectName("mainToolBar");
  bar->setIconSize(QSize(20, 20));
  bar->addActions({a.open, a.save});
  bar->addSeparator();
  bar->addActions({a.undo, a.redo, a.add_waypoint});
  bar->addSeparator();
  bar->addActions({a.fit_map, a.run, a.cancel});
  QToolBar* fence = addToolBar(tr("Fence"));
  fence->setObjectName("fenceToolBar");
  fence_tools_->install(nullptr, fence);
  connect(fence_tools_.get(), &FenceTools::message, this, [this](const QString& t) { showStatus(t, 10000); });
}

void MainWindow::connectIntents() {
  // Widgets ask; the edit controller checks and pushes undo commands; the presenter redraws.
  connect(map_, &gui::MapView::waypointMoved, edits_.get(), &EditController::moveWaypoint);
  connect(map_, &gui::MapView::waypointAddRequested, edits_.get(), &EditController::addWaypoint);
  connect(map_, &gui::MapView::waypointRemoveRequested, edits_.get(), &EditController::removeWaypoint);
  connect(table_model_, &gui::WaypointTableModel::editRequested, edits_.get(),
          &EditController::editWaypointField);
  connect(faults_, &gui::FaultPanel::faultAddRequested, edits_.get(), &EditController::addFault);
  connect(faults_, &gui::FaultPanel::faultEditRequested, edits_.get(), &EditController::editFault);
  connect(faults_, &gui::FaultPanel::faultRemoveRequested, edits_.get(), &EditController::removeFault);
  connect(edits_.get(), &EditController::faultEditRejected, faults_, &gui::FaultPanel::showEditProblem);
  connect(uncertainty_, &gui::UncertaintyPanel::presetChosen, edits_.get(), &EditController::setUncertaintyPreset);
  connect(edits_.get(), &EditController::applied, this, [this](const QString& t) { showStatus(t, 3000); });
  connect(edits_.get(), &EditController::rejected, this, [this](const QString& t) { showStatus(t, 10000); });
  connect(vehicle_, &VehiclePage::message, this, [this](const QString& t) { showStatus(t, 10000); });
  connect(battery_, &BatteryPage::message, this, [this](const QString& t) { showStatus(t, 10000); });
  connect(table_model_, &gui::WaypointTableModel::editRejected, this,
          [this](const QString& t) { showStatus(t, 10000); });
  connect(table_model_, &gui::WaypointTableModel::editWarned, this,
          [this](const QString& t) { showStatus(tr("Warning: %1").arg(t), 15000); });

  // Selection follows between the map and the table.
  connect(map_, &gui::MapView::waypointSelected, this, [this](int id) {
    const int row = table_model_->rowOf(id);
    if (row >= 0)
      table_->selectRow(row);
    else
      table_->clearSelection();
  });
  connect(map_, &gui::MapView::waypointActivated, this, [this](int id) {
    findChild<QDockWidget*>("waypointsDock")->raise();
    const int row = table_model_->rowOf(id);
    if (row >= 0) table_->scrollTo(table_model_->index(row, 0));
  });
  connect(
      table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
      [this](const QModelIndex& current) { map_->setSelectedWaypoint(table_model_->idAt(current.row())); });
  // The local position first; the WGS84 one (6 decimals, about 0.1 m) follows when the mission has a home.
  connect(map_, &gui::MapView::cursorMoved, this, [this](double x, double y) {
    cursor_xy_text_ = tr("x %1, y %2").arg(settings_.units.formatLength(x), settings_.units.formatLength(y));
    cursor_label_->setText(cursor_xy_text_);
  });
  connect(map_, &gui::MapView::cursorGeodeticMoved, this, [this](double lat, double lon) {
    cursor_label_->setText(
        tr("lat %1, lon %2 · %3")
            .arg(QString::number(lat, 'f', 6), QString::number(lon, 'f', 6), cursor_xy_text_));
  });

  connect(&doc_, &Document::modifiedChanged, this, &MainWindow::updateTitle);
  connect(&doc_, &Document::filePathChanged, this, &MainWindow::updateTitle);
  connect(&doc_, &Document::changed, this, &MainWindow::updateTitle);
  connect(&doc_, &Document::changed, this, &MainWindow::adaptToVehicle);
  connect(files_.get(), &FileController::message, this, [this](const QString& t) { showStatus(t); });
  connect(recent_.get(), &RecentFiles::openRequested, this, [this](const QString& path) {
    if (files_->maybeSave() && !files_->openFile(path) && !QFileInfo::exists(path)) recent_->remove(path);
  });
  connect(presenter_.get(), &MissionPresenter::statusMessage, this,
          [this](const QString& t) { showStatus(t); });
  connect(presenter_->runner(), &PlannerRunner::started, this, [this] {
    actions_->run->setEnabled(false);
    actions_->cancel->setEnabled(true);
  });
  auto idle = [this] {
    actions_->run->setEnabled(true);
    actions_->cancel->setEnabled(false);
  };
  connect(presenter_->runner(), &PlannerRunner::finished, this, idle);
  connect(presenter_->runner(), &PlannerRunner::failed, this, idle);
}

void MainWindow::connectActions() {
  StationActions& a = *actions_;
  connect(a.new_file, &QAction::triggered, files_.get(), &FileController::newDocument);
  connect(a.open, &QAction::triggered, files_.get(), &FileController::open);
  connect(a.save, &QAction::triggered, files_.get(), &FileController::save);
  connect(a.save_as, &QAction::triggered, files_.get(), &FileController::saveAs);
  connect(a.import_mission, &QAction::triggered, files_.get(), &FileController::importMission);
  connect(a.export_route, &QAction::triggered, route_export_.get(),
          &RouteExportController::exportChosenRoute);
  connect(route_export_.get(), &RouteExportController::availabilityChanged, a.export_route,
          &QAction::setEnabled);
  connect(route_export_.get(), &RouteExportController::message, this,
          [this](const QString& t) { showStatus(t); });
  connect(a.quit, &QAction::triggered, this, &QWidget::close);
  connect(a.add_waypoint, &QAction::triggered, this, [this] {
    const QPointF c = map_->transform().centre();
    edits_->addWaypoint(c.x(), c.y());
  });
  connect(a.remove_waypoint, &QAction::triggered, this, [this] {
    if (map_->selectedWaypoint() != 0)
      edits_->removeWaypoint(map_->selectedWaypoint());
    else
      showStatus(tr("Select a waypoint on the map or in the table first"));
  });
  connect(a.settings, &QAction::triggered, this, &MainWindow::editSettings);
  connect(a.fit_map, &QAction::triggered, map_, &gui::MapView::fitToMission);
  connect(a.zoom_in, &QAction::triggered, map_, &gui::MapView::zoomIn);
  connect(a.zoom_out, &QAction::triggered, map_, &gui::MapView::zoomOut);
  connect(a.show_tracks, &QAction::toggled, this, &MainWindow::setTracksShown);
  connect(a.show_map, &QAction::triggered, this, [this] { showTab(kMapTab); });
  connect(a.show_curves, &QAction::triggered, this, [this] { showTab(kCurvesTab); });
  connect(a.show_fly, &QAction::triggered, this, [this] { showTab(kFlyTab); });
  connect(a.run, &QAction::triggered, planner_, &gui::PlannerPanel::requestRun);
  connect(a.cancel, &QAction::triggered, presenter_->runner(), &PlannerRunner::cancel);
  connect(a.about, &QAction::triggered, this, [this] { AboutDialog(this).exec(); });
}

bool MainWindow::offerRecovery() {
  const auto found = AutosaveManager::recoverable();
  if (found.empty()) return false;
  const AutosaveManager::Recovery& r = found.front();
  const QString what =
      r.original_path.isEmpty() ? tr("a new mission") : QFileInfo(r.original_path).fileName();
  const auto answer = QMessageBox::question(
      this, tr("Recover unsaved changes"),
      tr("PDM Station did not close properly. Recover the unsaved changes to %1 from %2?")
          .arg(what, QLocale().toString(r.saved_at, QLocale::ShortFormat)),
      QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
  bool restored = false;
  if (answer == QMessageBox::Yes) {
    const ScenarioLoadResult loaded = loadScenarioFile(r.autosave_path.toStdString());
    if (loaded.ok()) {
      doc_.reset(*loaded.scenario, r.original_path, true);
      showStatus(tr("Recovered the unsaved changes to %1").arg(what));
      restored = true;
    }
  }
  for (const auto& f : found) AutosaveManager::removeRecovery(f);
  return restored;
}

void MainWindow::showTab(Tab tab) {
  tabs_->setCurrentIndex(tab);
}

void MainWindow::applySettings(const StationSettings& settings) {
  settings_ = settings;
  map_->setUnits(settings.units);
  map_->setTileDirectory(settings.tile_directory);
  fly_->mapView()->setUnits(settings.units);
  fly_->mapView()->setTileDirectory(settings.tile_directory);
  map_->setTracksVisible(settings.show_tracks);
  {
    const QSignalBlocker block(actions_->show_tracks);  // the settings are being applied, not changed
    actions_->show_tracks->setChecked(settings.show_tracks);
  }
  table_model_->setUnits(settings.units);
  presenter_->setCurveDt(settings.curve_dt_s);
  if (autosave_) autosave_->setInterval(settings.autosave_interval_s);
  route_export_->setMissionEnd(settings.export_land, settings.export_firmware);
}

void MainWindow::setFlyLayout(bool fly) {
  // The Fly mode needs the width for its map and plots, and the planning docks do not act on a replay:
  // they are hidden in its tab and come back as they were when another tab is shown.
  if (fly == fly_layout_) return;
  fly_layout_ = fly;
  if (fly) {
    planning_state_ = saveState();
    for (QDockWidget* d : findChildren<QDockWidget*>()) d->hide();
  } else {
    restoreState(planning_state_);
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!files_->maybeSave()) {
    event->ignore();
    return;
  }
  setFlyLayout(false);  // the saved window state is the planning layout
  presenter_->runner()->cancel();
  if (options_.interactive) {
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
  }
  event->accept();
}

void MainWindow::editSettings() {
  SettingsDialog dialog(settings_, planner_->plannerNames(), this);
  if (dialog.exec() != QDialog::Accepted) return;
  QSettings settings;
  dialog.settings().save(settings);
  applySettings(dialog.settings());
  showStatus(tr("Settings saved"));
}

void MainWindow::setTracksShown(bool shown) {
  settings_.show_tracks = shown;
  map_->setTracksVisible(shown);
  if (options_.interactive) {
    QSettings settings;
    settings_.save(settings);
  }
}

void MainWindow::updateTitle() {
  // The vehicle in the title: every prediction is of it, and a scenario may name any vehicle file.
  const QString vehicle = doc_.scenario().kinematic ? tr("kinematic point")
                                                    : QString::fromStdString(doc_.scenario().vehicle.name);
  setWindowTitle(tr("%1[*] — %2 — PDM Station").arg(doc_.displayName(), vehicle));
  setWindowModified(doc_.isModified());
}

void MainWindow::adaptToVehicle() {
  const bool kinematic = doc_.scenario().kinematic.has_value();
  for (gui::WaypointField f : {gui::WaypointField::Z, gui::WaypointField::Airspeed, gui::WaypointField::Bank})
    table_->setColumnHidden(static_cast<int>(f), kinematic);
  faults_->setEnabled(!kinematic);
  uncertainty_->setEnabled(!kinematic);
}

void MainWindow::showStatus(const QString& text, int timeout_ms) {
  statusBar()->showMessage(text, timeout_ms);
}

}  // namespace pdm::station
