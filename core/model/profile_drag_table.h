// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Profile drag coefficient C_D,p(alpha, Re) of the wing section from wind-tunnel data, interpolated
// bilinearly; |alpha| is used (symmetric section) and both axes are clamped to the table's range.
// A plain value type, immutable after construction, safe to share between threads.
#include <string>
#include <vector>

namespace pdm {

class ProfileDragTable {
 public:
  ProfileDragTable() = default;
  // cd[i][j] is the coefficient at reynolds[i] and alpha_deg[j]; both axes strictly increasing.
  ProfileDragTable(std::vector<double> alpha_deg, std::vector<double> reynolds,
                   std::vector<std::vector<double>> cd, std::string source = {});

  [[nodiscard]] double cd(double alpha_rad, double reynolds) const;
  [[nodiscard]] bool empty() const { return cd_.empty(); }
  [[nodiscard]] const std::vector<double>& alphaDeg() const { return alpha_deg_; }
  [[nodiscard]] const std::vector<double>& reynolds() const { return reynolds_; }
  [[nodiscard]] const std::vector<std::vector<double>>& values() const { return cd_; }
  [[nodiscard]] const std::string& source() const { return source_; }

  bool operator==(const ProfileDragTable&) const = default;

 private:
  std::vector<double> alpha_deg_;
  std::vector<double> reynolds_;
  std::vector<std::vector<double>> cd_;
  std::string source_;
};

}  // namespace pdm
