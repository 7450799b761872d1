// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Lower bounds on leg costs that know the heading a leg starts with (docs/planning.md section 17): the
// headings cut into `sectors` equal sectors, sector s holding [s, s + 1) * 2 pi / sectors (radians, math
// convention). For each leg from a place reached with a heading in a sector, a cost bound and the sectors
// the leg can arrive in. What a rung's FlightModel::headingSectorCosts() gives; plain data.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace pdm {

struct HeadingSectorCosts {
  struct Leg {
    double cost = std::numeric_limits<double>::infinity();  // +inf: the leg cannot be flown
    std::uint16_t first = 0;  // the sectors it arrives in: first, first + 1, ... (mod sectors), count of them
    std::uint16_t count = 0;
  };
  int sectors = 0;
  std::vector<int> from_ids;    // the places legs start from (the candidates)
  std::vector<int> to_ids;      // the places legs go to (the candidates, then the terminals it knows)
  std::vector<Leg> legs;        // from x sectors x to, row-major
  std::vector<Leg> from_start;  // per `to`: from the start state, whose heading is known

  [[nodiscard]] const Leg& leg(std::size_t from, int sector, std::size_t to) const {
    return legs[(from * static_cast<std::size_t>(sectors) + static_cast<std::size_t>(sector)) *
                    to_ids.size() +
                to];
  }
};

}  // namespace pdm
