// SPDX-License-Identifier: GPL-3.0-or-later
#include "document.h"

#include <QFileInfo>
#include <algorithm>

namespace pdm::station {

Document::Document(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this, [this] { setDirty(dirty_); });
}

Document::~Document() {
  // The undo stack is destroyed after the file path and emits cleanChanged() while it goes: nothing may
  // reach the title (which reads the path) or anyone else from a half-destroyed document.
  QObject::disconnect(&undo_, nullptr, this, nullptr);
  blockSignals(true);
}

QString Document::displayName() const {
  if (!file_path_.isEmpty()) return QFileInfo(file_path_).fileName();
  return scenario_.name.empty() ? tr("Untitled") : QString::fromStdString(scenario_.name);
}

void Document::reset(const Scenario& scenario, const QString& file_path, bool modified) {
  scenario_ = scenario;
  undo_.clear();
  setFilePath(file_path);
  setDirty(modified);
  emit changed(Change::All);
}

void Document::setFilePath(const QString& path) {
  if (path == file_path_) return;
  file_path_ = path;
  emit filePathChanged(path);
}

void Document::markSaved() {
  undo_.setClean();
  setDirty(false);
}

void Document::setScenario(const Scenario& scenario, Change what) {
  scenario_ = scenario;
  emit changed(what);
}

void Document::setWaypoint(const Waypoint& w) {
  for (Waypoint& existing : scenario_.waypoints)
    if (existing.id == w.id) existing = w;
  emit changed(Change::Waypoints);
}

void Document::setFault(std::size_t index, const MotorFault& fault) {
  if (index < scenario_.faults.size()) scenario_.faults[index] = fault;
  emit changed(Change::Faults);
}

void Document::insertFault(std::size_t index, const MotorFault& fault) {
  auto& list = scenario_.faults;
  list.insert(list.begin() + static_cast<std::ptrdiff_t>(std::min(index, list.size())), fault);
  emit changed(Change::Faults);
}

void Document::removeFault(std::size_t index) {
  if (index < scenario_.faults.size())
    scenario_.faults.erase(scenario_.faults.begin() + static_cast<std::ptrdiff_t>(index));
  emit changed(Change::Faults);
}

void Document::setDirty(bool dirty) {
  dirty_ = dirty;
  const bool modified = isModified();
  if (modified == last_modified_) return;
  last_modified_ = modified;
  emit modifiedChanged(modified);
}

}  // namespace pdm::station
