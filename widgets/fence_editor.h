// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The map's fence tool (docs/station.md, "Geofences and rally points"): with a tool chosen, mouse gestures
// on the map draw and edit the geofence's polygons and circles and the rally points. Add polygon: click the
// vertices, double-click or Enter to close it (at least 3), Escape to drop it; add circle: press at the
// centre and drag the radius; add rally point: click. Edit: drag a vertex, a circle's centre or its radius
// handle (east of the centre), a zone's inside (moves it whole; an inclusion zone only once selected, by a
// click on its edge) or a rally point; Delete removes the selected zone or rally point, I toggles a zone
// between inclusion and exclusion. Like the map it never
// changes the scenario: each finished gesture emits the whole new fence or rally list as an intent, which
// the app turns into one undo command; meanwhile preview() is what to draw. World metres (x east, y north).
// GUI thread only.
#include <QObject>
#include <QPointF>
#include <QString>
#include <optional>
#include <vector>

#include "mission/geofence.h"
#include "mission/rally_point.h"

namespace pdm::gui {

class FenceEditor : public QObject {
  Q_OBJECT

 public:
  enum class Tool { Off, Edit, AddPolygon, AddInclusionPolygon, AddCircle, AddRallyPoint };
  Q_ENUM(Tool)
  struct Selection {
    enum class Kind { None, Polygon, Circle, Rally };
    Kind kind = Kind::None;
    int index = -1;
    bool operator==(const Selection&) const = default;
  };

  explicit FenceEditor(QObject* parent = nullptr);

  // The fence and rally points as the document has them; drops a gesture in progress.
  void setFence(const std::optional<Geofence>& fence, const std::vector<RallyPoint>& rally,
                const std::vector<int>& waypoint_ids);
  void setTool(Tool tool);
  [[nodiscard]] Tool tool() const { return tool_; }
  [[nodiscard]] bool active() const { return tool_ != Tool::Off; }
  [[nodiscard]] const Selection& selection() const { return selection_; }
  void select(const Selection& s);

  // What to draw now: the document's fence, or the one the gesture in progress would make.
  [[nodiscard]] const Geofence& previewFence() const { return preview_; }
  [[nodiscard]] const std::vector<RallyPoint>& previewRally() const { return preview_rally_; }
  // The vertices of a polygon being drawn (not yet part of the fence).
  [[nodiscard]] const std::vector<QPointF>& sketch() const { return sketch_; }
  [[nodiscard]] bool busy() const { return drag_ != Drag::None || !sketch_.empty(); }

  // Gestures in world metres; `tolerance_m` is how far from a handle a press still takes it (a few pixels).
  // Each returns whether it used the event (the map then leaves it alone).
  bool press(QPointF world, double tolerance_m);
  bool move(QPointF world);
  bool release(QPointF world);
  bool doubleClick(QPointF world);
  bool key(int key);

  // The zone or rally point at a world point (for the map's tooltips and tests).
  [[nodiscard]] Selection hit(QPointF world, double tolerance_m) const;

 signals:
  void geofenceEdited(const pdm::Geofence& fence, const QString& what);
  void rallyPointsEdited(const std::vector<pdm::RallyPoint>& rally_points, const QString& what);
  void selectionChanged();
  void changed();  // the preview or the selection changed: repaint

 private:
  enum class Drag { None, Vertex, Polygon, CircleCentre, CircleRadius, Rally, NewCircle };
  void commitFence(const QString& what);
  void commitRally(const QString& what);
  void finishSketch();
  [[nodiscard]] int nextRallyId() const;

  Tool tool_ = Tool::Off;
  Geofence fence_, preview_;
  std::vector<RallyPoint> rally_, preview_rally_;
  std::vector<int> waypoint_ids_;
  Selection selection_;
  Drag drag_ = Drag::None;
  int vertex_ = -1;
  QPointF grab_, last_;
  bool moved_ = false;
  std::vector<QPointF> sketch_;
};

}  // namespace pdm::gui
