// SPDX-License-Identifier: GPL-3.0-or-later
#include "fence_editor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "mission/plane_geometry.h"

namespace pdm::gui {
namespace {

Vec2 vec(QPointF p) {
  return {p.x(), p.y()};
}

std::vector<Vec2> vertices(const FencePolygon& p) {
  std::vector<Vec2> v;
  for (const FencePoint& q : p.points) v.push_back({q.x_m, q.y_m});
  return v;
}

// The radius handle of a circle: east of its centre.
QPointF radiusHandle(const FenceCircle& c) {
  return {c.x_m + c.radius_m, c.y_m};
}

constexpr double kMinRadius_m = 10.0;

}  // namespace

FenceEditor::FenceEditor(QObject* parent) : QObject(parent) {}

void FenceEditor::setFence(const std::optional<Geofence>& fence, const std::vector<RallyPoint>& rally,
                           const std::vector<int>& waypoint_ids) {
  waypoint_ids_ = waypoint_ids;
  // The map hands the scene over often (a prediction arriving): a gesture survives an unchanged fence.
  if (fence.value_or(Geofence{}) == fence_ && rally == rally_) return;
  fence_ = fence.value_or(Geofence{});
  rally_ = rally;
  preview_ = fence_;
  preview_rally_ = rally_;
  drag_ = Drag::None;
  const auto count = [&](Selection::Kind k) {
    return static_cast<int>(k == Selection::Kind::Polygon  ? fence_.polygons.size()
                            : k == Selection::Kind::Circle ? fence_.circles.size()
                                                           : rally_.size());
  };
  if (selection_.kind != Selection::Kind::None && selection_.index >= count(selection_.kind)) select({});
  emit changed();
}

void FenceEditor::setTool(Tool tool) {
  if (tool == tool_) return;
  tool_ = tool;
  sketch_.clear();
  drag_ = Drag::None;
  preview_ = fence_;
  preview_rally_ = rally_;
  if (tool == Tool::Off) select({});
  emit changed();
}

void FenceEditor::select(const Selection& s) {
  if (s == selection_) return;
  selection_ = s;
  emit selectionChanged();
  emit changed();
}

FenceEditor::Selection FenceEditor::hit(QPointF world, double tol) const {
  const Vec2 p = vec(world);
  for (std::size_t i = 0; i < preview_rally_.size(); ++i)
    if (distance(p, {preview_rally_[i].x_m, preview_rally_[i].y_m}) <= 2.0 * tol)
      return {Selection::Kind::Rally, static_cast<int>(i)};
  // A boundary or a handle under the cursor wins; inside, the smallest zone around it (a no-fly zone drawn
  // inside a large inclusion fence is picked by a click on it, the fence by a click on its edge). An
  // inclusion zone usually holds the whole mission, so its inside takes the press only once the zone is
  // selected: otherwise every drag on the map would move it, and none would pan or pick a waypoint.
  Selection inside;
  const auto grabbable = [this](bool inclusion, Selection::Kind kind, std::size_t i) {
    return !inclusion || selection_ == Selection{kind, static_cast<int>(i)};
  };
  double smallest_m2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < preview_.circles.size(); ++i) {
    const FenceCircle& c = preview_.circles[i];
    const double d = distance(p, {c.x_m, c.y_m});
    if (std::abs(d - c.radius_m) <= tol || distance(p, vec(radiusHandle(c))) <= tol)
      return {Selection::Kind::Circle, static_cast<int>(i)};
    const double area_m2 = std::numbers::pi * c.radius_m * c.radius_m;
    if (d <= c.radius_m && area_m2 < smallest_m2 && grabbable(c.inclusion, Selection::Kind::Circle, i))
      inside = {Selection::Kind::Circle, static_cast<int>(i)}, smallest_m2 = area_m2;
  }
  for (std::size_t i = 0; i < preview_.polygons.size(); ++i) {
    const std::vector<Vec2> v = vertices(preview_.polygons[i]);
    for (std::size_t k = 0; k < v.size(); ++k)
      if (distancePointSegment(p, {v[k], v[(k + 1) % v.size()]}) <= tol)
        return {Selection::Kind::Polygon, static_cast<int>(i)};
    const double area_m2 = 0.5 * std::abs(signedDoubleArea(v));
    if (pointInPolygon(p, v) && area_m2 < smallest_m2 &&
        grabbable(preview_.polygons[i].inclusion, Selection::Kind::Polygon, i))
      inside = {Selection::Kind::Polygon, static_cast<int>(i)}, smallest_m2 = area_m2;
  }
  return inside;
}

bool FenceEditor::press(QPointF world, double tol) {
  if (!active()) return false;
  grab_ = last_ = world;
  moved_ = false;
  switch (tool_) {
    case Tool::Off:
      return false;
    case Tool::AddPolygon:
    case Tool::AddInclusionPolygon:
      sketch_.push_back(world);
      emit changed();
      return true;
    case Tool::AddCircle:
      preview_ = fence_;
      preview_.circles.push_back({false, world.x(), world.y(), kMinRadius_m});
      drag_ = Drag::NewCircle;
      emit changed();
      return true;
    case Tool::AddRallyPoint:
      preview_rally_ = rally_;
      preview_rally_.push_back({nextRallyId(), "", world.x(), world.y(), 0.0});
      commitRally(tr("Add rally point %1").arg(preview_rally_.back().id));
      return true;
    case Tool::Edit:
      break;
  }
  // Handles of the selection first (a vertex, a circle's centre or radius), then whatever is under the
  // cursor.
  const Vec2 p = vec(world);
  if (selection_.kind == Selection::Kind::Polygon) {
    const FencePolygon& poly = preview_.polygons[static_cast<std::size_t>(selection_.index)];
    for (std::size_t k = 0; k < poly.points.size(); ++k)
      if (distance(p, {poly.points[k].x_m, poly.points[k].y_m}) <= tol) {
        drag_ = Drag::Vertex;
        vertex_ = static_cast<int>(k);
        return true;
      }
  }
  if (selection_.kind == Selection::Kind::Circle) {
    const FenceCircle& c = preview_.circles[static_cast<std::size_t>(selection_.index)];
    if (distance(p, vec(radiusHandle(c))) <= tol) {
      drag_ = Drag::CircleRadius;
      return true;
    }
  }
  const Selection under = hit(world, tol);
  select(under);
  switch (under.kind) {
    case Selection::Kind::None:
      return false;  // the map pans or picks a waypoint
    case Selection::Kind::Polygon:
      drag_ = Drag::Polygon;
      break;
    case Selection::Kind::Circle:
      drag_ = Drag::CircleCentre;
      break;
    case Selection::Kind::Rally:
      drag_ = Drag::Rally;
      break;
  }
  return true;
}

bool FenceEditor::move(QPointF world) {
  if (drag_ == Drag::None) return false;
  const QPointF d = world - last_;
  last_ = world;
  moved_ = moved_ || world != grab_;
  const auto i = static_cast<std::size_t>(selection_.index);
  switch (drag_) {
    case Drag::None:
      break;
    case Drag::Vertex:
      preview_.polygons[i].points[static_cast<std::size_t>(vertex_)] = {world.x(), world.y()};
      break;
    case Drag::Polygon:
      for (FencePoint& q : preview_.polygons[i].points) q = {q.x_m + d.x(), q.y_m + d.y()};
      break;
    case Drag::CircleCentre:
      preview_.circles[i].x_m += d.x();
      preview_.circles[i].y_m += d.y();
      break;
    case Drag::CircleRadius:
    case Drag::NewCircle: {
      FenceCircle& c = drag_ == Drag::NewCircle ? preview_.circles.back() : preview_.circles[i];
      c.radius_m = std::max(kMinRadius_m, std::hypot(world.x() - c.x_m, world.y() - c.y_m));
      break;
    }
    case Drag::Rally:
      preview_rally_[i].x_m += d.x();
      preview_rally_[i].y_m += d.y();
      break;
  }
  emit changed();
  return true;
}

bool FenceEditor::release(QPointF world) {
  if (drag_ == Drag::None) return active() && tool_ != Tool::Edit;
  move(world);
  const Drag was = drag_;
  drag_ = Drag::None;
  if (was == Drag::NewCircle) {
    if (preview_.circles.back().radius_m <= kMinRadius_m) {  // a click, not a drag: nothing drawn
      preview_ = fence_;
      emit changed();
      return true;
    }
    select({Selection::Kind::Circle, static_cast<int>(preview_.circles.size()) - 1});
    commitFence(tr("Add no-fly circle"));
    return true;
  }
  if (!moved_) return true;
  switch (was) {
    case Drag::Vertex:
      commitFence(tr("Move fence vertex"));
      break;
    case Drag::Polygon:
      commitFence(tr("Move fence polygon"));
      break;
    case Drag::CircleCentre:
      commitFence(tr("Move fence circle"));
      break;
    case Drag::CircleRadius:
      commitFence(tr("Resize fence circle"));
      break;
    case Drag::Rally:
      commitRally(
          tr("Move rally point %1").arg(preview_rally_[static_cast<std::size_t>(selection_.index)].id));
      break;
    default:
      break;
  }
  return true;
}

bool FenceEditor::doubleClick(QPointF world) {
  if (tool_ != Tool::AddPolygon && tool_ != Tool::AddInclusionPolygon) return active();
  // The double-click's own press added its point already; a doubled last point is dropped.
  if (!sketch_.empty() && sketch_.back() == world && sketch_.size() > 3) sketch_.pop_back();
  finishSketch();
  return true;
}

bool FenceEditor::key(int key) {
  if (!active()) return false;
  if (key == Qt::Key_Escape && busy()) {
    sketch_.clear();
    drag_ = Drag::None;
    preview_ = fence_;
    preview_rally_ = rally_;
    emit changed();
    return true;
  }
  if ((key == Qt::Key_Return || key == Qt::Key_Enter) && !sketch_.empty()) {
    finishSketch();
    return true;
  }
  const auto i = static_cast<std::size_t>(selection_.index);
  if (key == Qt::Key_Delete || key == Qt::Key_Backspace) {
    switch (selection_.kind) {
      case Selection::Kind::None:
        return false;
      case Selection::Kind::Polygon:
        preview_.polygons.erase(preview_.polygons.begin() + static_cast<long>(i));
        break;
      case Selection::Kind::Circle:
        preview_.circles.erase(preview_.circles.begin() + static_cast<long>(i));
        break;
      case Selection::Kind::Rally: {
        const int id = preview_rally_[i].id;
        preview_rally_.erase(preview_rally_.begin() + static_cast<long>(i));
        select({});
        commitRally(tr("Remove rally point %1").arg(id));
        return true;
      }
    }
    select({});
    commitFence(tr("Remove fence zone"));
    return true;
  }
  if (key == Qt::Key_I &&
      (selection_.kind == Selection::Kind::Polygon || selection_.kind == Selection::Kind::Circle)) {
    bool& inclusion = selection_.kind == Selection::Kind::Polygon ? preview_.polygons[i].inclusion
                                                                  : preview_.circles[i].inclusion;
    inclusion = !inclusion;
    commitFence(inclusion ? tr("Make the zone an inclusion fence") : tr("Make the zone a no-fly zone"));
    return true;
  }
  return false;
}

void FenceEditor::finishSketch() {
  if (sketch_.size() < 3) return;  // keep collecting: a polygon needs 3 points
  FencePolygon p;
  p.inclusion = tool_ == Tool::AddInclusionPolygon;
  for (const QPointF& q : sketch_) p.points.push_back({q.x(), q.y()});
  sketch_.clear();
  preview_ = fence_;
  preview_.polygons.push_back(std::move(p));
  select({Selection::Kind::Polygon, static_cast<int>(preview_.polygons.size()) - 1});
  commitFence(preview_.polygons.back().inclusion ? tr("Add inclusion polygon") : tr("Add no-fly polygon"));
}

void FenceEditor::commitFence(const QString& what) {
  const Geofence next = preview_;
  preview_ = fence_;  // until the document answers with setFence()
  emit geofenceEdited(next, what);
  emit changed();
}

void FenceEditor::commitRally(const QString& what) {
  const std::vector<RallyPoint> next = preview_rally_;
  preview_rally_ = rally_;
  emit rallyPointsEdited(next, what);
  emit changed();
}

int FenceEditor::nextRallyId() const {
  // Above every waypoint and rally id, from 101 (docs/formats.md: the import's numbering).
  int top = 100;
  for (int id : waypoint_ids_) top = std::max(top, id);
  for (const RallyPoint& r : rally_) top = std::max(top, r.id);
  return top + 1;
}

}  // namespace pdm::gui
