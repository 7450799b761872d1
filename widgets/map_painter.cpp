// SPDX-License-Identifier: GPL-3.0-or-later
#include "map_painter.h"

#include <QCoreApplication>
#include <QPainterPath>
#include <QtMath>
#include <algorithm>
#include <cmath>

#include "fence_painter.h"
#include "label_placer.h"

namespace pdm::gui {
namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("MapPainter", text);
}

// The smallest 1, 2 or 5 times a power of ten that is >= v.
double niceStep(double v) {
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= v) return m * p;
  return 10.0 * p;
}

QString distanceText(double display_value, const DisplayUnits& units) {
  if (units.lengthUnit() == QLatin1String("m") && std::abs(display_value) >= 1000.0)
    return QString::number(display_value / 1000.0, 'g', 4) + QStringLiteral(" km");
  return QString::number(display_value, 'g', 6) + QLatin1Char(' ') + units.lengthUnit();
}

// A diamond of half-diagonal `r` at `c`: the point of no return.
void drawDiamond(QPainter& p, QPointF c, double r, const QColor& fill) {
  QPolygonF d;
  d << c + QPointF(0, -r) << c + QPointF(r, 0) << c + QPointF(0, r) << c + QPointF(-r, 0);
  p.setPen(QPen(Qt::white, 1.6));
  p.setBrush(fill);
  p.drawPolygon(d);
  p.setPen(QPen(QColor(30, 30, 30), 0.8));
  p.setBrush(Qt::NoBrush);
  p.drawPolygon(d);
}

void drawArrowHead(QPainter& p, QPointF a, QPointF b, const QColor& color, double size) {
  const QPointF d = b - a;
  const double len = std::hypot(d.x(), d.y());
  if (len < 4 * size) return;
  const QPointF u = d / len, n(-u.y(), u.x());
  const QPointF tip = a + d * 0.5 + u * size;
  QPolygonF head;
  head << tip << tip - u * 2 * size + n * size << tip - u * 2 * size - n * size;
  p.setPen(Qt::NoPen);
  p.setBrush(color);
  p.drawPolygon(head);
}

}  // namespace

void MapPainter::paint(QPainter& p, const MapScene& scene, const MapTransform& t, const Options& o) const {
  p.setRenderHint(QPainter::Antialiasing, true);
  if (!o.over_tiles) p.fillRect(QRectF(QPointF(0, 0), t.size()), kBackground);
  drawGrid(p, t, o.units, o.over_tiles);
  FencePainter::drawZones(p, scene, t);

  QVector<QPointF> initial;
  for (int id : scene.initial_route)
    if (const Waypoint* w = scene.find(id)) initial << QPointF(w->x_m, w->y_m);
  drawRoute(p, initial, t, QPen(kInitialRoute, 1.6, Qt::DashLine), true);

  QPen candidate_pen(kCandidateRoute, 1.3, Qt::DashDotLine);
  for (const auto& route : scene.candidate_routes)
    if (route != scene.chosen_route) drawRoute(p, scene.routeAfterFault(route), t, candidate_pen, false);

  drawRoute(p, scene.flown_track, t, QPen(kFlownTrack, 2.6, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin),
            false);
  const bool tracks = o.show_tracks && !scene.tracks.empty();
  if (!scene.chosen_route.empty()) {
    // Under its track the chosen route's straight legs only guide the eye: the aircraft cannot fly them.
    QColor guide = scene.chosen_color;
    if (tracks) guide.setAlpha(kGuideAlpha);
    drawRoute(p, scene.routeAfterFault(scene.chosen_route), t,
              QPen(guide, tracks ? 1.6 : 4.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin), true);
  }
  if (tracks) drawTracks(p, scene, t);

  drawRunway(p, scene, t);
  drawWaypoints(p, scene, t, o);
  FencePainter::drawRallyPoints(p, scene, t);
  drawFault(p, scene, t);
  drawVehicle(p, scene, t);
  drawSampleFailures(p, scene, t);
  drawNoReturn(p, scene, t);
  drawScaleBar(p, t, o.units);
  drawNorthArrow(p, t);
  if (o.show_legend) drawLegend(p, scene, t, tracks);
}

void MapPainter::drawTracks(QPainter& p, const MapScene& scene, const MapTransform& t) const {
  // The chosen route's last, so that it stays on top where tracks cross.
  for (bool chosen : {false, true})
    for (const MapTrack& track : scene.tracks)
      if (track.chosen == chosen)
        drawRoute(p, track.points, t,
                  QPen(track.color, chosen ? kChosenTrackWidthPx : kTrackWidthPx, Qt::SolidLine, Qt::RoundCap,
                       Qt::RoundJoin),
                  false);
}

// An x per failed sample on a white halo, in a dark shade of the route's colour: on the route's own track
// (same hue, as wide as the cross's strokes) a plain x in the track colour could not be told from the line.
void MapPainter::drawSampleFailures(QPainter& p, const MapScene& scene, const MapTransform& t) const {
  const QPen halo(QColor(255, 255, 255, 235), kFailureCrossWidthPx + 2.4, Qt::SolidLine, Qt::RoundCap);
  for (const MapTrack& track : scene.tracks) {
    const QPen cross(failureCrossColor(track.color), kFailureCrossWidthPx, Qt::SolidLine, Qt::RoundCap);
    for (const QPen& pen : {halo, cross}) {
      p.setPen(pen);
      for (const QPointF& f : track.failures) {
        const QPointF c = t.toScreen(f);
        p.drawLine(c + QPointF(-kFailureCrossHalfPx, -kFailureCrossHalfPx),
                   c + QPointF(kFailureCrossHalfPx, kFailureCrossHalfPx));
        p.drawLine(c + QPointF(-kFailureCrossHalfPx, kFailureCrossHalfPx),
                   c + QPointF(kFailureCrossHalfPx, -kFailureCrossHalfPx));
      }
    }
  }
}

QColor MapPainter::failureCrossColor(const QColor& route) {
  return route.darker(230);
}

void MapPainter::drawNoReturn(QPainter& p, const MapScene& scene, const MapTransform& t) const {
  QFont f = p.font();
  f.setPointSizeF(7.5);
  f.setBold(true);
  p.setFont(f);
  const QFontMetricsF metrics(f);
  // Each label beside its diamond and inside the view: south-east where it always was, else south-west,
  // north-east or north-west (a point of no return near the map's edge), clear of the other labels.
  LabelPlacer placer(QRectF(QPointF(0, 0), t.size()), {});
  for (const MapTrack& track : scene.tracks) {
    if (!track.no_return) continue;
    const QPointF c = t.toScreen(*track.no_return);
    drawDiamond(p, c, track.chosen ? 7.0 : 5.5, track.color);
    const QString label = track.chosen ? tr("no return after %1 s").arg(track.no_return_t_s, 0, 'f', 0)
                                       : tr("%1 s").arg(track.no_return_t_s, 0, 'f', 0);
    const QRectF text = metrics.boundingRect(label).adjusted(-3, -1, 3, 1);  // around the baseline origin
    const QSizeF s = text.size();
    const double east = c.x() + 10 + text.left(), west = c.x() - 10 - s.width();
    const double south = c.y() + 16 + text.top(), north = c.y() - 10 - s.height();
    const QRectF box = placer.placeAmong({QRectF(QPointF(east, south), s), QRectF(QPointF(west, south), s),
                                          QRectF(QPointF(east, north), s), QRectF(QPointF(west, north), s)});
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 215));
    p.drawRoundedRect(box, 2, 2);
    p.setPen(track.color.darker(140));
    p.drawText(box.topLeft() - text.topLeft(), label);
  }
}

void MapPainter::drawGrid(QPainter& p, const MapTransform& t, const DisplayUnits& units,
                          bool over_tiles) const {
  // Over map tiles the grid stays readable as a reference without hiding the map under it.
  QColor grid = kGrid, axis = kGrid.darker(115);
  if (over_tiles) {
    grid = QColor(255, 255, 255, 90);
    axis = QColor(255, 255, 255, 150);
  }
  const QRectF world = t.visibleWorld();
  const double px_per_display_unit = t.scale() * units.lengthFromDisplay(1.0);
  const double step = niceStep(110.0 / px_per_display_unit);  // display units between lines
  const double step_m = units.lengthFromDisplay(step);
  QFont f = p.font();
  f.setPointSizeF(7.5);
  p.setFont(f);
  const double width = t.size().width(), height = t.size().height();
  for (double x = std::ceil(world.left() / step_m) * step_m; x <= world.right(); x += step_m) {
    const double sx = t.toScreen({x, 0}).x();
    p.setPen(QPen(std::abs(x) < step_m / 2 ? axis : grid, 1.0));
    p.drawLine(QPointF(sx, 0), QPointF(sx, height));
    p.setPen(QColor(120, 120, 110));
    p.drawText(QPointF(sx + 3, 12), distanceText(units.lengthToDisplay(x), units));
  }
  for (double y = std::ceil(world.top() / step_m) * step_m; y <= world.bottom(); y += step_m) {
    const double sy = t.toScreen({0, y}).y();
    p.setPen(QPen(std::abs(y) < step_m / 2 ? axis : grid, 1.0));
    p.drawLine(QPointF(0, sy), QPointF(width, sy));
    p.setPen(QColor(120, 120, 110));
    p.drawText(QPointF(3, sy - 3), distanceText(units.lengthToDisplay(y), units));
  }
}

void MapPainter::drawRoute(QPainter& p, const QVector<QPointF>& world, const MapTransform& t, const QPen& pen,
                           bool arrows) const {
  if (world.size() < 2) return;
  QPolygonF screen;
  for (const QPointF& w : world) screen << t.toScreen(w);
  p.setPen(pen);
  p.setBrush(Qt::NoBrush);
  p.drawPolyline(screen);
  if (!arrows) return;
  for (int i = 1; i < screen.size(); ++i)
    drawArrowHead(p, screen[i - 1], screen[i], pen.color(), 2.0 + pen.widthF());
}

void MapPainter::drawRunway(QPainter& p, const MapScene& scene, const MapTransform& t) const {
  const Waypoint* home = scene.find(1);
  if (!home) return;
  const QPointF c = t.toScreen({home->x_m, home->y_m});
  // A runway of fixed screen size along x (east-west), the origin of the local frame.
  const QRectF runway(c.x() - 26, c.y() - 5, 52, 10);
  p.setPen(QPen(QColor(70, 70, 70), 1.0));
  p.setBrush(QColor(95, 95, 95));
  p.drawRoundedRect(runway, 2, 2);
  p.setPen(QPen(Qt::white, 1.2, Qt::DashLine));
  p.drawLine(QPointF(runway.left() + 4, c.y()), QPointF(runway.right() - 4, c.y()));
}

void MapPainter::drawWaypoints(QPainter& p, const MapScene& scene, const MapTransform& t,
                               const Options& o) const {
  QFont id_font = p.font();
  id_font.setPointSizeF(7.5);
  id_font.setBold(true);
  QFont label_font = p.font();
  label_font.setPointSizeF(7.5);
  label_font.setBold(false);
  const double r = kWaypointRadiusPx;
  QVector<QRectF> markers;
  for (const Waypoint& w : scene.waypoints) {
    const QPointF c = t.toScreen({w.x_m, w.y_m});
    markers.push_back(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r));
    const bool visited = std::find(scene.visited.begin(), scene.visited.end(), w.id) != scene.visited.end();
    const QColor fill = w.id == 1 ? QColor(60, 60, 60) : (visited ? kVisitedWaypoint : kWaypoint);
    if (w.id == o.selected_id) {
      p.setPen(QPen(QColor(255, 190, 0), 4.0));
      p.setBrush(Qt::NoBrush);
      p.drawEllipse(c, r + 3, r + 3);
    }
    p.setPen(QPen(Qt::white, 1.5));
    p.setBrush(fill);
    p.drawEllipse(c, r, r);
    p.setFont(id_font);
    p.setPen(Qt::white);
    p.drawText(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r), Qt::AlignCenter, QString::number(w.id));
  }

  // Labels after every marker, placed around their markers so that crowded missions stay legible.
  LabelPlacer placer(QRectF(QPointF(0, 0), t.size()), markers);
  QVector<QPointF> chosen = scene.routeAfterFault(scene.chosen_route);
  if (o.show_tracks)
    for (const MapTrack& track : scene.tracks)
      if (track.chosen) chosen = track.points;  // what is drawn thick, not the guide under it
  for (int i = 1; i < chosen.size(); ++i)
    placer.keepClear(QLineF(t.toScreen(chosen[i - 1]), t.toScreen(chosen[i])));
  const QFontMetricsF metrics(label_font);
  p.setFont(label_font);
  for (const Waypoint& w : scene.waypoints) {
    const QPointF c = t.toScreen({w.x_m, w.y_m});
    QString label = QStringLiteral("R %1").arg(w.reward, 0, 'g', 6);
    if (scene.altitudes) label += QStringLiteral(" · ") + o.units.formatLength(w.z_m);
    if (!w.name.empty()) label = QString::fromStdString(w.name) + QStringLiteral(" · ") + label;
    const QRectF text = metrics.boundingRect(label).adjusted(-3, -1, 3, 1);  // around the baseline origin
    const QRectF box = placer.place(c, r, text.size());
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 200));
    p.drawRoundedRect(box, 2, 2);
    p.setPen(QColor(30, 30, 30));
    p.drawText(box.topLeft() - text.topLeft(), label);
  }
}

void MapPainter::drawFault(QPainter& p, const MapScene& scene, const MapTransform& t) const {
  if (!scene.fault_point) return;
  const QPointF c = t.toScreen(*scene.fault_point);
  p.setPen(QPen(kFault, 3.0, Qt::SolidLine, Qt::RoundCap));
  p.drawLine(c + QPointF(-7, -7), c + QPointF(7, 7));
  p.drawLine(c + QPointF(-7, 7), c + QPointF(7, -7));
  QFont f = p.font();
  f.setPointSizeF(8);
  f.setBold(true);
  p.setFont(f);
  p.drawText(c + QPointF(10, 14), tr("fault"));
}

void MapPainter::drawVehicle(QPainter& p, const MapScene& scene, const MapTransform& t) const {
  if (!scene.vehicle) return;
  const QPointF c = t.toScreen(*scene.vehicle);
  // An arrowhead along the heading (screen y points down, the heading is clockwise from north).
  p.save();
  p.translate(c);
  p.rotate(scene.vehicle_heading_deg);
  QPolygonF body;
  body << QPointF(0, -13) << QPointF(9, 10) << QPointF(0, 5) << QPointF(-9, 10);
  p.setPen(QPen(Qt::white, 2.0));
  p.setBrush(kVehicle);
  p.drawPolygon(body);
  p.restore();
}

void MapPainter::drawScaleBar(QPainter& p, const MapTransform& t, const DisplayUnits& units) const {
  const double px_per_display_unit = t.scale() * units.lengthFromDisplay(1.0);
  const double length = niceStep(100.0 / px_per_display_unit);
  const double px = length * px_per_display_unit;
  const double bottom = t.size().height() - 16;
  const double right = t.size().width() - 16;
  const QPointF a(right - px, bottom), b(right, bottom);
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(255, 255, 255, 210));
  p.drawRect(QRectF(a.x() - 6, a.y() - 18, px + 12, 28));
  p.setPen(QPen(QColor(30, 30, 30), 2.0));
  p.drawLine(a, b);
  p.drawLine(a, a - QPointF(0, 6));
  p.drawLine(b, b - QPointF(0, 6));
  QFont f = p.font();
  f.setPointSizeF(8);
  f.setBold(false);
  p.setFont(f);
  p.drawText(QRectF(a.x(), a.y() - 18, px, 12), Qt::AlignCenter, distanceText(length, units));
}

void MapPainter::drawNorthArrow(QPainter& p, const MapTransform& t) const {
  const QPointF c(t.size().width() - 30, 42);
  QPolygonF arrow;
  arrow << c + QPointF(0, -20) << c + QPointF(9, 10) << c + QPointF(0, 4) << c + QPointF(-9, 10);
  p.setPen(QPen(QColor(30, 30, 30), 1.2));
  p.setBrush(QColor(30, 30, 30));
  p.drawPolygon(arrow);
  QFont f = p.font();
  f.setPointSizeF(9);
  f.setBold(true);
  p.setFont(f);
  p.drawText(QRectF(c.x() - 10, c.y() + 10, 20, 16), Qt::AlignCenter, QStringLiteral("N"));
}

void MapPainter::drawLegend(QPainter& p, const MapScene& scene, const MapTransform& t, bool tracks) const {
  struct Entry {
    QString text;
    QPen pen;
    bool diamond = false;  // a marker, not a line
    bool cross = false;    // the x of a sample's failure
  };
  QVector<Entry> entries{{tr("initial route"), QPen(kInitialRoute, 1.6, Qt::DashLine)}};
  const auto named = [](const QString& label, const QString& planning) {
    return label.isEmpty() ? planning : label;
  };
  if (scene.fault_point || (!scene.flown_label.isEmpty() && !scene.flown_track.isEmpty()))
    entries.push_back({named(scene.flown_label, tr("flown before the fault")), QPen(kFlownTrack, 2.6)});
  if (!scene.candidate_routes.empty())
    entries.push_back(
        {named(scene.candidate_label, tr("other candidates")), QPen(kCandidateRoute, 1.3, Qt::DashDotLine)});
  const MapTrack* chosen_track = nullptr;
  for (const MapTrack& track : scene.tracks)
    if (track.chosen) chosen_track = &track;
  if (tracks) {
    const QColor c = chosen_track ? chosen_track->color : scene.tracks.front().color;
    entries.push_back({tr("predicted track"), QPen(c, kChosenTrackWidthPx)});
    if (!scene.chosen_route.empty()) {
      QColor guide = scene.chosen_color;
      guide.setAlpha(kGuideAlpha);
      entries.push_back({tr("chosen route, straight legs"), QPen(guide, 1.6)});
    }
  } else if (!scene.chosen_route.empty()) {
    entries.push_back({named(scene.chosen_label, tr("chosen route")), QPen(scene.chosen_color, 4.0)});
  }
  for (const MapTrack& track : scene.tracks)
    if (track.no_return) {
      entries.push_back({tr("point of no return"), QPen(track.color), true});
      break;
    }
  for (const MapTrack& track : scene.tracks)
    if (!track.failures.isEmpty()) {
      entries.push_back({tr("where a sample failed"),
                         QPen(failureCrossColor(track.color), kFailureCrossWidthPx), false, true});
      break;
    }
  QFont f = p.font();
  f.setPointSizeF(8);
  f.setBold(false);
  p.setFont(f);
  const double row = 16, width = 190;
  const double height = 8 + row * entries.size();
  const QRectF box(10, t.size().height() - 10 - height, width, height);
  p.setPen(QPen(QColor(200, 200, 190)));
  p.setBrush(QColor(255, 255, 255, 225));
  p.drawRoundedRect(box, 3, 3);
  for (int i = 0; i < entries.size(); ++i) {
    const double y = box.top() + 4 + row * i + row / 2;
    if (entries[i].diamond) {
      drawDiamond(p, QPointF(box.left() + 23, y), 5.5, entries[i].pen.color());
    } else if (entries[i].cross) {
      p.setPen(entries[i].pen);
      const QPointF c(box.left() + 23, y);
      const double h = kFailureCrossHalfPx;
      p.drawLine(c + QPointF(-h, -h), c + QPointF(h, h));
      p.drawLine(c + QPointF(-h, h), c + QPointF(h, -h));
    } else {
      p.setPen(entries[i].pen);
      p.drawLine(QPointF(box.left() + 8, y), QPointF(box.left() + 38, y));
    }
    p.setPen(QColor(30, 30, 30));
    p.drawText(QPointF(box.left() + 46, y + 4), entries[i].text);
  }
}

}  // namespace pdm::gui
