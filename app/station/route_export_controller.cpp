// SPDX-License-Identifier: GPL-3.0-or-later
#include "route_export_controller.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QRegularExpression>

#include "failure_text.h"
#include "io/number_text.h"
#include "io/predicted_route_export.h"
#include "mission_presenter.h"

namespace pdm::station {
namespace {

QString reasonText(FailureReason reason) {
  return gui::failureReasonText(reason);
}

}  // namespace

RouteExportController::RouteExportController(MissionPresenter* presenter, QWidget* dialog_parent,
                                             QObject* parent)
    : QObject(parent), presenter_(presenter), dialog_parent_(dialog_parent) {
  connect(presenter_, &MissionPresenter::chosenRouteChanged, this,
          [this] { emit availabilityChanged(canExport()); });
}

bool RouteExportController::canExport() const {
  return presenter_->chosenRouteProblem() != nullptr && !presenter_->chosenRoute().empty();
}

QString RouteExportController::fileFilter() {
  return tr(
      "QGroundControl plan (*.plan);;Mission Planner waypoints (*.waypoints);;Google Earth KML (*.kml);;"
      "GeoJSON (*.geojson);;CSV with predictions (*.csv)");
}

bool RouteExportController::exportChosenRoute() {
  if (!canExport()) {
    emit message(tr("Run the planner and choose a candidate route first"));
    return false;
  }
  QString selected_filter;
  // Beside the mission (or where the last export went), named after it, so that routes find their mission.
  const QFileInfo mission(mission_path_);
  const QString dir = !last_directory_.isEmpty() ? last_directory_
                      : mission_path_.isEmpty()  ? QDir::homePath()
                                                 : mission.absolutePath();
  const QString base =
      mission_path_.isEmpty() ? QStringLiteral("route") : mission.completeBaseName() + "-route";
  const QString start = QDir(dir).filePath(base);  // the chosen file type adds the extension
  QString path =
      QFileDialog::getSaveFileName(dialog_parent_, tr("Export route"), start, fileFilter(), &selected_filter);
  if (path.isEmpty()) return false;
  if (QFileInfo(path).suffix().isEmpty()) {
    // "QGroundControl plan (*.plan)" -> ".plan": the chosen file type decides when the name does not.
    const auto match = QRegularExpression(QStringLiteral("\\*(\\.[a-z]+)")).match(selected_filter);
    if (match.hasMatch()) path += match.captured(1);
  }
  last_directory_ = QFileInfo(path).absolutePath();
  const Outcome outcome = exportRoute(path);
  if (!interactive_) return outcome.written;
  if (!outcome.written)
    QMessageBox::critical(dialog_parent_, tr("Cannot export route"),
                          tr("%1 was not written:\n%2").arg(QDir::toNativeSeparators(path), outcome.error));
  else if (!outcome.warning.isEmpty())
    QMessageBox::warning(dialog_parent_, tr("Route predicted to fail"), outcome.warning);
  return outcome.written;
}

RouteExportController::Outcome RouteExportController::exportRoute(const QString& path) {
  Outcome outcome;
  const auto problem = presenter_->chosenRouteProblem();
  const std::vector<int> route = presenter_->chosenRoute();
  const auto format = formatFromPath(path.toStdString());
  if (!problem || route.empty()) {
    outcome.error = tr("there is no chosen route: run the planner and choose a candidate");
  } else if (!format) {
    outcome.error = tr("cannot tell the format from the extension of %1 (use .plan, .waypoints, .kml, "
                       ".geojson or .csv)")
                        .arg(QFileInfo(path).fileName());
  }
  if (!outcome.error.isEmpty()) {
    emit message(tr("Route not exported: %1").arg(outcome.error));
    return outcome;
  }

  // The prediction and save `pdm export` makes (core exportPredictedRoute): flown from the state at the
  // fault, for the CSV's arrival columns.
  RouteExportOptions options;
  options.format = *format;
  options.land = land_;
  options.firmware = firmware_;
  const PredictedRouteExport exported = exportPredictedRoute(*problem, route, options, path.toStdString());
  if (!exported.written) {
    outcome.error = QString::fromStdString(exported.error);
    emit message(tr("Route not exported: %1").arg(outcome.error));
    return outcome;
  }
  const pdm::RoutePrediction& prediction = exported.prediction;
  outcome.written = true;
  if (!prediction.outcome.ok())
    outcome.warning =
        tr("The simulator predicts route %1 to fail (%2 at t = %3 s); it was exported anyway.")
            .arg(QString::fromStdString(idListText(route)), reasonText(prediction.outcome.failure),
                 QString::number(prediction.outcome.failure_time_s, 'f', 1));
  emit message(outcome.warning.isEmpty()
                   ? tr("Exported route %1 to %2")
                         .arg(QString::fromStdString(idListText(route)), QDir::toNativeSeparators(path))
                   : tr("Exported route %1 to %2 (predicted to fail)")
                         .arg(QString::fromStdString(idListText(route)), QDir::toNativeSeparators(path)));
  return outcome;
}

}  // namespace pdm::station
