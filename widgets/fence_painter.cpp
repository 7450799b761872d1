// SPDX-License-Identifier: GPL-3.0-or-later
#include "fence_painter.h"

#include <QCoreApplication>
#include <QPainterPath>
#include <QPainterPathStroker>

namespace pdm::gui {
namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("FencePainter", text);
}

QPainterPath zonePath(const FencePolygon& poly, const MapTransform& t) {
  QPainterPath path;
  QPolygonF screen;
  for (const FencePoint& q : poly.points) screen << t.toScreen({q.x_m, q.y_m});
  path.addPolygon(screen);
  path.closeSubpath();
  return path;
}

QPainterPath zonePath(const FenceCircle& c, const MapTransform& t, double extra_m = 0.0) {
  QPainterPath path;
  const double r = (c.radius_m + extra_m) * t.scale();
  path.addEllipse(t.toScreen({c.x_m, c.y_m}), r, r);
  return path;
}

void drawZone(QPainter& p, const QPainterPath& zone, bool inclusion, double margin_px,
              const MapTransform& t) {
  const QColor edge = inclusion ? FencePainter::kInclusion : FencePainter::kExclusion;
  if (margin_px > 0.5) {
    // The margin as a band along the boundary: the track keeps out of it on the zone's side too.
    QPainterPathStroker band;
    band.setWidth(2.0 * margin_px);
    QColor c = edge;
    c.setAlpha(35);
    p.setPen(Qt::NoPen);
    p.setBrush(c);
    p.drawPath(band.createStroke(zone));
  }
  if (inclusion) {
    // Grey the ground outside: the aircraft must not go there.
    QPainterPath outside;
    outside.addRect(QRectF(QPointF(0, 0), t.size()));
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0, 0, 0, 22));
    p.drawPath(outside.subtracted(zone));
    p.setPen(QPen(edge, 2.0, Qt::DashDotLine));
    p.setBrush(Qt::NoBrush);
    p.drawPath(zone);
    return;
  }
  QColor fill = edge;
  fill.setAlpha(45);
  p.setPen(QPen(edge, 1.8));
  p.setBrush(fill);
  p.drawPath(zone);
  QColor hatch = edge;
  hatch.setAlpha(90);
  p.setBrush(QBrush(hatch, Qt::BDiagPattern));
  p.setPen(Qt::NoPen);
  p.drawPath(zone);
}

void drawFlag(QPainter& p, QPointF c, const QColor& color, bool landing) {
  p.setPen(QPen(QColor(40, 40, 40), 1.4));
  p.drawLine(c, c + QPointF(0, -22));
  QPolygonF flag;
  flag << c + QPointF(0, -22) << c + QPointF(14, -17) << c + QPointF(0, -12);
  p.setPen(QPen(Qt::white, 1.0));
  p.setBrush(color);
  p.drawPolygon(flag);
  p.setPen(QPen(color.darker(130), 2.0));
  p.setBrush(landing ? color : QColor(255, 255, 255));
  p.drawEllipse(c, 4.5, 4.5);
}

}  // namespace

void FencePainter::drawZones(QPainter& p, const MapScene& scene, const MapTransform& t) {
  if (!scene.geofence) return;
  const Geofence& f = scene.geofence.value();
  const double margin_px = f.margin_m * t.scale();
  p.save();
  for (const FencePolygon& poly : f.polygons) drawZone(p, zonePath(poly, t), poly.inclusion, margin_px, t);
  for (const FenceCircle& c : f.circles) drawZone(p, zonePath(c, t), c.inclusion, margin_px, t);
  p.restore();
}

void FencePainter::drawRallyPoints(QPainter& p, const MapScene& scene, const MapTransform& t) {
  p.save();
  QFont f = p.font();
  f.setPointSizeF(7.5);
  f.setBold(true);
  p.setFont(f);
  const QFontMetricsF metrics(f);
  const int landing = scene.chosen_route.empty() ? 0 : scene.chosen_route.back();
  for (const RallyPoint& r : scene.rally_points) {
    const QPointF c = t.toScreen({r.x_m, r.y_m});
    const bool lands = r.id == landing;
    drawFlag(p, c, kRally, lands);
    QString label = QStringLiteral("%1%2").arg(r.id).arg(
        r.name.empty() ? QString() : QStringLiteral(" ") + QString::fromStdString(r.name));
    if (lands) label += tr(" · lands here");
    const QPointF at = c + QPointF(16, -12);
    const QRectF box = metrics.boundingRect(label).adjusted(-3, -1, 3, 1).translated(at);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 215));
    p.drawRoundedRect(box, 2, 2);
    p.setPen(kRally.darker(160));
    p.drawText(at, label);
  }
  // The chosen route's points of no return toward the rally points.
  for (const MapScene::LandingNoReturn& n : scene.rally_no_return) {
    const QPointF c = t.toScreen(n.point);
    QPolygonF d;
    d << c + QPointF(0, -6) << c + QPointF(6, 0) << c + QPointF(0, 6) << c + QPointF(-6, 0);
    p.setPen(QPen(Qt::white, 1.4));
    p.setBrush(kRally);
    p.drawPolygon(d);
    const QPointF at = c + QPointF(10, -8);
    const QRectF box = metrics.boundingRect(n.label).adjusted(-3, -1, 3, 1).translated(at);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 215));
    p.drawRoundedRect(box, 2, 2);
    p.setPen(kRally.darker(160));
    p.drawText(at, n.label);
  }
  p.restore();
}

void FencePainter::drawEditing(QPainter& p, const FenceEditor& editor, const MapTransform& t) {
  if (!editor.active()) return;
  p.save();
  const Geofence& f = editor.previewFence();
  const FenceEditor::Selection& s = editor.selection();
  auto handle = [&](QPointF world, bool round) {
    const QPointF c = t.toScreen(world);
    p.setPen(QPen(QColor(30, 30, 30), 1.2));
    p.setBrush(QColor(255, 210, 0));
    if (round)
      p.drawEllipse(c, 5.0, 5.0);
    else
      p.drawRect(QRectF(c - QPointF(4.5, 4.5), QSizeF(9, 9)));
  };
  using Kind = FenceEditor::Selection::Kind;
  if (s.kind == Kind::Polygon && s.index < static_cast<int>(f.polygons.size())) {
    const FencePolygon& poly = f.polygons[static_cast<std::size_t>(s.index)];
    p.setPen(QPen(QColor(255, 190, 0), 3.0));
    p.setBrush(Qt::NoBrush);
    p.drawPath(zonePath(poly, t));
    for (const FencePoint& q : poly.points) handle({q.x_m, q.y_m}, false);
  } else if (s.kind == Kind::Circle && s.index < static_cast<int>(f.circles.size())) {
    const FenceCircle& c = f.circles[static_cast<std::size_t>(s.index)];
    p.setPen(QPen(QColor(255, 190, 0), 3.0));
    p.setBrush(Qt::NoBrush);
    p.drawPath(zonePath(c, t));
    handle({c.x_m, c.y_m}, true);
    handle({c.x_m + c.radius_m, c.y_m}, false);
  } else if (s.kind == Kind::Rally && s.index < static_cast<int>(editor.previewRally().size())) {
    const RallyPoint& r = editor.previewRally()[static_cast<std::size_t>(s.index)];
    p.setPen(QPen(QColor(255, 190, 0), 3.0));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(t.toScreen({r.x_m, r.y_m}), 9.0, 9.0);
  }
  if (!editor.sketch().empty()) {
    QPolygonF screen;
    for (const QPointF& q : editor.sketch()) screen << t.toScreen(q);
    const bool inclusion = editor.tool() == FenceEditor::Tool::AddInclusionPolygon;
    p.setPen(QPen(inclusion ? kInclusion : kExclusion, 2.0, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(screen);
    for (const QPointF& q : editor.sketch()) handle(q, false);
  }
  p.restore();
}

}  // namespace pdm::gui
