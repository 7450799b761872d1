// SPDX-License-Identifier: GPL-3.0-or-later
#include "map_tracks.h"

namespace pdm::station {

gui::MapTrack predictedTrack(const RoutePrediction& prediction, double from_t_s, const QColor& color,
                             bool chosen) {
  gui::MapTrack track;
  track.color = color;
  track.chosen = chosen;
  // The sample at from_t_s itself joins the track to the end of the flown one.
  for (const TrajectorySample& s : prediction.trajectory.samples)
    if (s.t_s >= from_t_s - 1e-9) track.points << QPointF(s.x_m, s.y_m);
  // Under uncertainty the point at the risk level, where the station computed one.
  const PointOfNoReturn& p = prediction.uncertain && prediction.uncertain->no_return_at_risk
                                 ? *prediction.uncertain->no_return_at_risk
                                 : prediction.no_return;
  if (p.kind == PointOfNoReturn::Kind::At) {
    track.no_return = QPointF(p.x_m, p.y_m);
    track.no_return_t_s = p.t_s;
  }
  if (prediction.uncertain)
    for (const UncertainPrediction::Point& f : prediction.uncertain->failures) track.failures << QPointF(f.x_m, f.y_m);
  return track;
}

}  // namespace pdm::station
