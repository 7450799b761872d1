// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/planned_route.h"

#include <limits>

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

Kinematics PlannedRoute::arrivalBefore(std::size_t pos) const {
  return pos == 0 ? legs_->model().start() : at_[pos - 1];
}

void PlannedRoute::set(const std::vector<int>& body) {
  std::size_t same = 0;
  const bool fresh = leg_j_.empty();
  if (!fresh)
    while (same < body.size() && same < body_.size() && body[same] == body_[same]) ++same;
  if (!fresh && same == body.size() && same == body_.size()) return;
  body_ = body;
  at_.resize(body_.size());
  leg_j_.resize(body_.size() + 1);
  flyable_ = true;
  for (std::size_t i = same; i <= body_.size(); ++i) {
    const LegEstimate leg = legs_->leg(idBefore(i), arrivalBefore(i), idAt(i));
    leg_j_[i] = leg.flyable ? leg.cost : kInf;
    if (i < body_.size()) at_[i] = leg.flyable ? leg.end : arrivalBefore(i);
  }
  energy_j_ = 0.0;
  for (double e : leg_j_) {
    energy_j_ += e;
    if (!(e < kInf)) flyable_ = false;
  }
}

double PlannedRoute::insertionEnergy(int id, std::size_t pos) const {
  const LegEstimate in = legs_->leg(idBefore(pos), arrivalBefore(pos), id);
  if (!in.flyable) return kInf;
  const LegEstimate out = legs_->leg(id, in.end, idAt(pos));
  if (!out.flyable) return kInf;
  double delta = in.cost + out.cost - leg_j_[pos];
  if (pos < body_.size()) {  // the leg after, from the heading the new one arrives with
    const LegEstimate next = legs_->leg(idAt(pos), out.end, idAt(pos + 1));
    if (!next.flyable) return kInf;
    delta += next.cost - leg_j_[pos + 1];
  }
  return delta;
}

double PlannedRoute::removalSaving(std::size_t pos) const {
  const LegEstimate across = legs_->leg(idBefore(pos), arrivalBefore(pos), idAt(pos + 1));
  if (!across.flyable) return -kInf;
  double saving = leg_j_[pos] + leg_j_[pos + 1] - across.cost;
  if (pos + 1 < body_.size()) {
    const LegEstimate next = legs_->leg(idAt(pos + 1), across.end, idAt(pos + 2));
    if (next.flyable) saving += leg_j_[pos + 2] - next.cost;
  }
  return saving;
}

}  // namespace pdm
