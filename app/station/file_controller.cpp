// SPDX-License-Identifier: GPL-3.0-or-later
#include "file_controller.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>

#include "io/mission_import.h"
#include "io/scenario_io.h"
#include "io/waypoint_limits.h"
#include "recent_files.h"

namespace pdm::station {
namespace {

constexpr int kProblemsShown = 12;
const char* kFilter = QT_TRANSLATE_NOOP("FileController", "PDM scenarios (*.json);;All files (*)");

// A small mission around home: the starting point of File > New.
Scenario newScenario() {
  Scenario s;
  s.name = "New mission";
  s.waypoints = {{1, "Home", 0, 0, 0, s.vehicle.default_airspeed_mps, s.vehicle.default_bank_deg, 0},
                 {2, "", 1500, 1500, 400, s.vehicle.default_airspeed_mps, s.vehicle.default_bank_deg, 50}};
  s.initial_route = {1, 2, 1};
  return s;
}

// How many plausibility warnings (docs/formats.md) the mission's waypoints have.
int plausibilityWarnings(const Scenario& s) {
  std::size_t n = 0;
  for (const Waypoint& w : s.waypoints) n += waypointWarnings(s.vehicle, s.home.alt_amsl_m, w).size();
  return static_cast<int>(n);
}

}  // namespace

FileController::FileController(Document* doc, RecentFiles* recent, QWidget* dialog_parent, QObject* parent)
    : QObject(parent), doc_(doc), recent_(recent), dialog_parent_(dialog_parent) {}

bool FileController::maybeSave() {
  if (!doc_->isModified() || !interactive_) return true;
  const auto answer = QMessageBox::warning(
      dialog_parent_, tr("Unsaved changes"),
      tr("The mission \"%1\" has unsaved changes. Save them first?").arg(doc_->displayName()),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save) return save();
  return answer == QMessageBox::Discard;
}

bool FileController::newDocument() {
  if (!maybeSave()) return false;
  const auto result = parseScenarioText(writeScenarioText(newScenario()), {});
  doc_->reset(result.ok() ? *result.scenario : newScenario(), QString());
  emit message(tr("New mission"));
  return true;
}

bool FileController::open() {
  if (!maybeSave()) return false;
  const QString path =
      QFileDialog::getOpenFileName(dialog_parent_, tr("Open scenario"), startDirectory(), tr(kFilter));
  if (path.isEmpty()) return false;
  return openFile(path);
}

bool FileController::openFile(const QString& path) {
  const ScenarioLoadResult result = loadScenarioFile(path.toStdString());
  if (!result.ok()) {
    QStringList problems;
    for (const LoadIssue& i : result.issues) problems << QString::fromStdString(i.toString());
    reportLoadFailure(path, tr("Cannot open scenario"), problems);
    return false;
  }
  // The caller asked about unsaved changes already (open(), the recent-files menu goes through here too).
  doc_->reset(*result.scenario, QFileInfo(path).absoluteFilePath());
  if (recent_) recent_->add(path);
  emit loaded(path);
  const int warned = plausibilityWarnings(*result.scenario);
  emit message(warned == 0
                   ? tr("Opened %1").arg(QDir::toNativeSeparators(path))
                   : tr("Opened %1: %n waypoint value(s) the vehicle cannot fly as planned (amber in the "
                        "Waypoints table; the cell's tool tip says why)",
                        nullptr, warned)
                         .arg(QDir::toNativeSeparators(path)));
  return true;
}

bool FileController::openExample(const QString& path) {
  const ScenarioLoadResult result = loadScenarioFile(path.toStdString());
  if (!result.ok()) {
    QStringList problems;
    for (const LoadIssue& i : result.issues) problems << QString::fromStdString(i.toString());
    reportLoadFailure(path, tr("Cannot open the example"), problems);
    return false;
  }
  Scenario s = *result.scenario;
  // A vehicle named by a path relative to the example's folder goes inline: the mission has no folder yet.
  if (s.vehicle_ref.find('/') != std::string::npos || s.vehicle_ref.ends_with(".json")) s.vehicle_ref.clear();
  doc_->reset(s, QString());
  emit loaded(path);
  emit message(tr("Opened the example mission %1 (File > Save As keeps your changes)")
                   .arg(QFileInfo(path).fileName()));
  return true;
}

bool FileController::importMission() {
  if (!maybeSave()) return false;
  const QString path = QFileDialog::getOpenFileName(
      dialog_parent_, tr("Import mission"), startDirectory(),
      tr("Ground-station missions (*.plan *.waypoints);;QGroundControl plan (*.plan);;"
         "Mission Planner waypoints (*.waypoints);;All files (*)"));
  if (path.isEmpty()) return false;
  return importMissionFile(path);
}

bool FileController::importMissionFile(const QString& path) {
  const MissionImportResult result = pdm::importMissionFile(path.toStdString(), MissionImportOptions{});
  if (!result.ok()) {
    QStringList problems;
    for (const std::string& p : result.problems()) problems << QString::fromStdString(p);
    reportLoadFailure(path, tr("Cannot import mission"), problems);
    return false;
  }
  // Not a scenario file: no file name (Save asks for one), and modified so that nothing is lost unasked.
  doc_->reset(*result.scenario, QString(), true);
  emit loaded(path);
  emit message(tr("Imported %n waypoint(s) from %1", nullptr, static_cast<int>(result.file.waypoints.size()))
                   .arg(QDir::toNativeSeparators(path)));
  return true;
}

bool FileController::save() {
  if (doc_->filePath().isEmpty()) return saveAs();
  return saveTo(doc_->filePath());
}

bool FileController::saveAs() {
  QString path =
      QFileDialog::getSaveFileName(dialog_parent_, tr("Save scenario as"), startDirectory(), tr(kFilter));
  if (path.isEmpty()) return false;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
  return saveTo(path);
}

bool FileController::saveTo(const QString& path) {
  Scenario s = doc_->scenario();
  // A vehicle file path is relative to the scenario's directory: writing elsewhere inlines the vehicle.
  const bool moved = QFileInfo(path).absolutePath() != QFileInfo(doc_->filePath()).absolutePath();
  if (moved && (s.vehicle_ref.find('/') != std::string::npos || s.vehicle_ref.ends_with(".json")))
    s.vehicle_ref.clear();
  std::string error;
  try {
    saveScenarioFile(s, path.toStdString());
  } catch (const FileError& e) {
    error = e.what();
  }
  if (!error.empty()) {
    const QString reason = QString::fromStdString(error);
    emit saveFailed(path, reason);
    emit message(tr("Saving failed: %1").arg(reason));
    if (interactive_)
      QMessageBox::critical(dialog_parent_, tr("Cannot save"),
                            tr("%1 could not be written:\n%2").arg(QDir::toNativeSeparators(path), reason));
    return false;
  }
  doc_->setFilePath(QFileInfo(path).absoluteFilePath());
  doc_->markSaved();
  if (recent_) recent_->add(path);
  emit saved(path);
  emit message(tr("Saved %1").arg(QDir::toNativeSeparators(path)));
  return true;
}

void FileController::reportLoadFailure(const QString& path, const QString& title, QStringList problems) {
  if (problems.isEmpty()) problems << tr("the file could not be read");
  emit loadFailed(path, problems);
  emit message(tr("%1 was not opened: %n problem(s)", nullptr, static_cast<int>(problems.size()))
                   .arg(QFileInfo(path).fileName()));
  if (!interactive_) return;
  QMessageBox box(QMessageBox::Warning, title,
                  tr("%1 has %n problem(s); the current mission is unchanged.", nullptr,
                     static_cast<int>(problems.size()))
                      .arg(QDir::toNativeSeparators(path)),
                  QMessageBox::Ok, dialog_parent_);
  QStringList shown = problems.mid(0, kProblemsShown);
  if (problems.size() > kProblemsShown)
    shown << tr("... and %1 more (see Show Details)").arg(problems.size() - kProblemsShown);
  box.setInformativeText(QStringLiteral("• ") + shown.join(QStringLiteral("\n• ")));
  box.setDetailedText(problems.join(QLatin1Char('\n')));
  box.exec();
}

QString FileController::startDirectory() const {
  if (!doc_->filePath().isEmpty()) return QFileInfo(doc_->filePath()).absolutePath();
  if (recent_ && !recent_->files().isEmpty()) return QFileInfo(recent_->files().first()).absolutePath();
  return QDir::homePath();
}

}  // namespace pdm::station
