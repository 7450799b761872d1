// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The station's geofence and rally point editing (docs/station.md, "Geofences and rally points"): the Fence
// menu and toolbar (edit, add a no-fly polygon, an inclusion polygon, a no-fly circle, a rally point; toggle
// the selected zone between inclusion and exclusion; delete it; set the margin), which choose the map's fence
// tool (widgets/fence_editor.h), and the answer to its intents: each gesture's new fence or rally list is
// checked against the loader's rules (home inside a no-fly zone is refused, as in a file) and pushed as one
// undo command, or refused with the reason. Warnings the file would get from `pdm validate` (a waypoint in a
// zone, the initial route crossing one) are shown, not refused. GUI thread only; borrows the document and
// the map, which must outlive it.
#include <QActionGroup>
#include <QObject>
#include <QString>
#include <vector>

#include "document.h"
#include "map_view.h"

class QMenu;
class QToolBar;
class QWidget;

namespace pdm::station {

class FenceTools : public QObject {
  Q_OBJECT

 public:
  FenceTools(Document* doc, gui::MapView* map, QWidget* dialog_parent);

  // Adds the actions to a menu and a toolbar (either may be null).
  void install(QMenu* menu, QToolBar* bar);
  [[nodiscard]] QAction* toolAction(gui::FenceEditor::Tool tool) const;
  [[nodiscard]] QAction* toggleInclusionAction() const { return toggle_; }
  [[nodiscard]] QAction* deleteAction() const { return delete_; }
  [[nodiscard]] QAction* marginAction() const { return margin_; }

 public slots:
  void setGeofence(const pdm::Geofence& fence, const QString& what);
  void setRallyPoints(const std::vector<pdm::RallyPoint>& rally_points, const QString& what);
  // Asks for the margin in metres (a dialog), then sets it.
  void editMargin();
  void setMargin(double margin_m);

 signals:
  void message(const QString& text);

 private:
  // Pushes the edited scenario as one undo step when it differs from the document's.
  void pushEdit(Scenario next, const QString& what);
  // Pushes `command` when `result` passes the loader's rules; reports either way.
  bool pushChecked(QUndoCommand* command, const Scenario& result);
  void updateActions();

  Document* doc_;
  gui::MapView* map_;
  QWidget* dialog_parent_;
  QActionGroup* tools_;
  std::vector<std::pair<gui::FenceEditor::Tool, QAction*>> tool_actions_;
  QAction* toggle_;
  QAction* delete_;
  QAction* margin_;
};

}  // namespace pdm::station
