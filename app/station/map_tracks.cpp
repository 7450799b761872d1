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
  if (prediction.no_return.kind == PointOfNoReturn::Kind::At) {
    track.no_return = QPointF(prediction.no_return.x_m, prediction.no_return.y_m);
    track.no_return_t_s = prediction.no_return.t_s;
  }
  if (prediction.uncertain)
    for (const UncertainPrediction::Point& f : prediction.uncertain->failures) track.failures << QPointF(f.x_m, f.y_m);
  return track;
}

}  // namespace pdm::station
