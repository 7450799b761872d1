// SPDX-License-Identifier: GPL-3.0-or-later
#include "fence_tools.h"

#include <QInputDialog>
#include <QMenu>
#include <QStringList>
#include <QToolBar>
#include <memory>

#include "mission/fence_warnings.h"
#include "scenario_validation.h"
#include "scenario_edit_command.h"

namespace pdm::station {

using Tool = gui::FenceEditor::Tool;

FenceTools::FenceTools(Document* doc, gui::MapView* map, QWidget* dialog_parent)
    : QObject(nullptr), doc_(doc), map_(map), dialog_parent_(dialog_parent), tools_(new QActionGroup(this)) {
  tools_->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);
  const struct {
    Tool tool;
    const char* text;
    const char* tip;
  } entries[] = {
      {Tool::Edit, QT_TR_NOOP("&Edit fence and rally points"),
       QT_TR_NOOP(
           "Select a zone or rally point on the map and drag it, its vertices, a circle's centre or its "
           "radius handle; I toggles inclusion, Delete removes it")},
      {Tool::AddPolygon, QT_TR_NOOP("Add no-fly &polygon"),
       QT_TR_NOOP("Click the vertices of a no-fly zone on the map; double-click or Enter closes it, Escape "
                  "drops it")},
      {Tool::AddInclusionPolygon, QT_TR_NOOP("Add &inclusion polygon"),
       QT_TR_NOOP(
           "Click the vertices of a zone the aircraft must stay inside; double-click or Enter closes it")},
      {Tool::AddCircle, QT_TR_NOOP("Add no-fly &circle"),
       QT_TR_NOOP("Press at the centre of a no-fly circle and drag out its radius")},
      {Tool::AddRallyPoint, QT_TR_NOOP("Add &rally point"),
       QT_TR_NOOP("Click an alternate landing site: routes may end there (without home's reward)")},
  };
  for (const auto& e : entries) {
    auto* a = new QAction(tr(e.text), this);
    a->setCheckable(true);
    a->setToolTip(tr(e.tip));
    a->setStatusTip(tr(e.tip));
    a->setObjectName(QStringLiteral("fenceTool%1").arg(static_cast<int>(e.tool)));
    tools_->addAction(a);
    tool_actions_.push_back({e.tool, a});
    connect(a, &QAction::toggled, this, [this, tool = e.tool](bool on) {
      gui::FenceEditor* editor = map_->fenceEditor();
      if (on)
        editor->setTool(tool);
      else if (editor->tool() == tool)
        editor->setTool(Tool::Off);
      updateActions();
    });
  }
  toggle_ = new QAction(tr("Toggle &inclusion / exclusion"), this);
  toggle_->setShortcut(QKeySequence(Qt::Key_I));
  toggle_->setShortcutContext(Qt::WidgetShortcut);
  delete_ = new QAction(tr("&Delete zone or rally point"), this);
  margin_ = new QAction(tr("Fence &margin..."), this);
  margin_->setToolTip(
      tr("How far inside every inclusion zone and outside every no-fly zone the track keeps"));
  connect(toggle_, &QAction::triggered, this, [this] { map_->fenceEditor()->key(Qt::Key_I); });
  connect(delete_, &QAction::triggered, this, [this] { map_->fenceEditor()->key(Qt::Key_Delete); });
  connect(margin_, &QAction::triggered, this, &FenceTools::editMargin);
  gui::FenceEditor* editor = map_->fenceEditor();
  connect(editor, &gui::FenceEditor::geofenceEdited, this, &FenceTools::setGeofence);
  connect(editor, &gui::FenceEditor::rallyPointsEdited, this, &FenceTools::setRallyPoints);
  connect(editor, &gui::FenceEditor::selectionChanged, this, &FenceTools::updateActions);
  updateActions();
}

void FenceTools::install(QMenu* menu, QToolBar* bar) {
  if (menu) {
    for (const auto& [tool, a] : tool_actions_) menu->addAction(a);
    menu->addSeparator();
    menu->addActions({toggle_, delete_, margin_});
  }
  if (bar)
    for (const auto& [tool, a] : tool_actions_) bar->addAction(a);
}

QAction* FenceTools::toolAction(Tool tool) const {
  for (const auto& [t, a] : tool_actions_)
    if (t == tool) return a;
  return nullptr;
}

void FenceTools::updateActions() {
  const auto kind = map_->fenceEditor()->selection().kind;
  using Kind = gui::FenceEditor::Selection::Kind;
  toggle_->setEnabled(kind == Kind::Polygon || kind == Kind::Circle);
  delete_->setEnabled(kind != Kind::None);
}

void FenceTools::setGeofence(const Geofence& fence, const QString& what) {
  Scenario next = doc_->scenario();
  if (fence.empty() && fence.margin_m == 0.0)  // no zone and no margin: no `geofence` at all
    next.geofence.reset();
  else
    next.geofence = fence;
  pushEdit(std::move(next), what);
}

void FenceTools::setRallyPoints(const std::vector<RallyPoint>& rally_points, const QString& what) {
  Scenario next = doc_->scenario();
  next.rally_points = rally_points;
  pushEdit(std::move(next), what);
}

void FenceTools::pushEdit(Scenario next, const QString& what) {
  auto command =
      std::make_unique<ScenarioEditCommand>(doc_, std::move(next), what, Document::Change::Waypoints);
  if (!command->changes()) return;
  const Scenario after = command->after();
  pushChecked(command.release(), after);
}

void FenceTools::editMargin() {
  const Geofence current = doc_->scenario().geofence.value_or(Geofence{});
  bool ok = false;
  const double m = QInputDialog::getDouble(dialog_parent_, tr("Fence margin"),
                                           tr("Distance the track keeps from every zone's boundary (m):"),
                                           current.margin_m, 0.0, 10000.0, 0, &ok);
  if (ok) setMargin(m);
}

void FenceTools::setMargin(double margin_m) {
  Geofence fence = doc_->scenario().geofence.value_or(Geofence{});
  fence.margin_m = margin_m;
  setGeofence(fence, tr("Fence margin %1 m").arg(margin_m, 0, 'g', 6));
}

bool FenceTools::pushChecked(QUndoCommand* command, const Scenario& result) {
  std::unique_ptr<QUndoCommand> owned(command);
  const std::vector<LoadIssue> issues = validateScenario(result);
  if (!issues.empty()) {
    QStringList lines;
    for (const LoadIssue& i : issues) lines << QString::fromStdString(i.toString());
    emit message(tr("%1 was not applied: %2").arg(owned->text(), lines.join(QStringLiteral("; "))));
    return false;
  }
  const QString text = owned->text();
  doc_->undoStack()->push(owned.release());
  QStringList warnings;
  for (const FenceWarning& w : fenceWarnings(result))
    warnings << QString::fromStdString(w.path + ": " + w.message);
  emit message(warnings.isEmpty() ? text
                                  : tr("%1 (warning: %2)").arg(text, warnings.join(QStringLiteral("; "))));
  return true;
}

}  // namespace pdm::station
