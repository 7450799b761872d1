// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The open mission: the Scenario, its file name, and the QUndoStack of every edit. Widgets never change it;
// the app turns their intents into undo commands whose redo()/undo() call one of the mutators below, each
// of which emits changed() once, so an edit (or its undo) is one change for the views and one baseline
// prediction. Modified = the undo stack is not at its clean index. GUI thread only.
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <vector>

#include "mission/scenario.h"

namespace pdm::station {

class Document : public QObject {
  Q_OBJECT

 public:
  enum class Change { All, Waypoints, Faults, Uncertainty };
  Q_ENUM(Change)

  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  [[nodiscard]] const Scenario& scenario() const { return scenario_; }
  [[nodiscard]] QUndoStack* undoStack() { return &undo_; }
  [[nodiscard]] QString filePath() const { return file_path_; }
  [[nodiscard]] QString displayName() const;
  [[nodiscard]] bool isModified() const { return !undo_.isClean() || dirty_; }

  // Replaces the whole scenario (open, new, recover) and clears the history.
  void reset(const Scenario& scenario, const QString& file_path, bool modified = false);
  void setFilePath(const QString& path);
  void markSaved();

  // Mutators for undo commands. Waypoints are addressed by id, faults by index.
  // setScenario replaces the scenario but keeps the history and the file: for an edit that reaches past one
  // list (a waypoint with the route and fault onsets through it), applied as a whole.
  void setScenario(const Scenario& scenario, Change what);
  void setWaypoint(const Waypoint& w);  // replaces the waypoint with w.id
  void setFault(std::size_t index, const MotorFault& fault);
  void insertFault(std::size_t index, const MotorFault& fault);
  void removeFault(std::size_t index);

 signals:
  void changed(pdm::station::Document::Change what);
  void filePathChanged(const QString& path);
  void modifiedChanged(bool modified);

 private:
  void setDirty(bool dirty);

  Scenario scenario_;
  QUndoStack undo_;
  QString file_path_;
  bool dirty_ = false;  // modified without an undo step (a recovered autosave)
  bool last_modified_ = false;
};

}  // namespace pdm::station
