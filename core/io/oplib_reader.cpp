// SPDX-License-Identifier: GPL-3.0-or-later
// OPLib's .oplib reader (io/op_instance.h): TSPLIB 95's header and sections (G. Reinelt, TSPLIB 95) with
// OPLib's COST_LIMIT and NODE_SCORE_SECTION (G. Kobeaga, M. Merino, J. A. Lozano).
#include <algorithm>
#include <cctype>
#include <map>
#include <string>

#include "io/op_instance.h"
#include "io/op_text_fields.h"
#include "io/waypoint_limits.h"

namespace pdm {
namespace {

constexpr std::size_t kMaxNodes = 5000;  // the kinematic rung tabulates every leg: n^2 lengths

std::string lineRef(std::size_t line) {
  return "line " + std::to_string(line);
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

struct Line {
  std::size_t number;
  std::string_view text;
};

// Where each (i, j) of an explicit matrix comes in the data, by TSPLIB's EDGE_WEIGHT_FORMAT.
bool matrixOrder(const std::string& format, std::size_t n,
                 std::vector<std::pair<std::size_t, std::size_t>>& order) {
  order.clear();
  auto rows = [&](bool upper_part, bool diagonal) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if ((upper_part ? j > i : j < i) || (diagonal && i == j)) order.emplace_back(i, j);
  };
  auto cols = [&](bool upper_part, bool diagonal) {
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; ++i)
        if ((upper_part ? i < j : i > j) || (diagonal && i == j)) order.emplace_back(i, j);
  };
  if (format == "FULL_MATRIX") {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) order.emplace_back(i, j);
  } else if (format == "UPPER_ROW") {
    rows(true, false);
  } else if (format == "LOWER_ROW") {
    rows(false, false);
  } else if (format == "UPPER_DIAG_ROW") {
    rows(true, true);
  } else if (format == "LOWER_DIAG_ROW") {
    rows(false, true);
  } else if (format == "UPPER_COL") {
    cols(true, false);
  } else if (format == "LOWER_COL") {
    cols(false, false);
  } else if (format == "UPPER_DIAG_COL") {
    cols(true, true);
  } else if (format == "LOWER_DIAG_COL") {
    cols(false, true);
  } else {
    return false;
  }
  return true;
}

class OplibParser {
 public:
  OplibParser(std::string_view text, const std::string& name) {
    inst_.name = name;
    std::size_t pos = 0, number = 0;
    while (pos <= text.size()) {
      const std::size_t eol = std::min(text.find('\n', pos), text.size());
      std::string_view line = text.substr(pos, eol - pos);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      lines_.push_back({++number, line});
      pos = eol + 1;
    }
  }

  OpReadResult run() {
    std::size_t i = 0;
    while (i < lines_.size() && !eof_) i = keyword(i);
    finish();
    OpReadResult r;
    r.issues = issues_.take();
    if (r.issues.empty()) r.instance = std::move(inst_);
    return r;
  }

 private:
  static bool isKeywordLine(std::string_view line) {
    const std::string t = trim(line);
    return !t.empty() && std::isalpha(static_cast<unsigned char>(t.front()));
  }

  // Reads the keyword line at i (skipping blank lines); returns the next line to read.
  std::size_t keyword(std::size_t i) {
    const Line& l = lines_[i];
    const std::string t = trim(l.text);
    if (t.empty()) return i + 1;
    if (!std::isalpha(static_cast<unsigned char>(t.front()))) {
      issues_.add(lineRef(l.number), "expected a keyword (data outside a section)");
      return i + 1;
    }
    std::string key, value;
    if (const auto colon = t.find(':'); colon != std::string::npos) {
      key = upper(trim(std::string_view(t).substr(0, colon)));
      value = trim(std::string_view(t).substr(colon + 1));
    } else {
      const auto f = op_text::fields(t);
      key = upper(f.front());
      value = trim(std::string_view(t).substr(f.front().size()));
    }
    if (key.size() > 8 && key.compare(key.size() - 8, 8, "_SECTION") == 0)
      return section(key, i + 1, l.number);
    header(key, value, l.number);
    return i + 1;
  }

  void header(const std::string& key, const std::string& value, std::size_t line) {
    auto numberOf = [&](double lo, const char* rule) -> std::optional<double> {
      const auto v = op_text::number(value);
      if (!v || *v < lo) {
        issues_.add(lineRef(line), key + " must be " + rule + " (found '" + value + "')");
        return std::nullopt;
      }
      return v;
    };
    if (key == "EOF") {
      eof_ = true;
    } else if (key == "NAME") {
      if (!value.empty()) inst_.name = value;
    } else if (key == "COMMENT" || key == "DISPLAY_DATA_TYPE" || key == "CAPACITY") {
      // Free text, or of no use to the orienteering problem.
    } else if (key == "TYPE") {
      if (upper(value) != "OP")
        issues_.add(lineRef(line), "TYPE must be OP (an orienteering instance), found '" + value + "'");
    } else if (key == "DIMENSION") {
      if (dimension_) issues_.add(lineRef(line), "DIMENSION given twice");
      if (const auto v = numberOf(2.0, "a whole number >= 2")) {
        if (*v != std::floor(*v) || *v > static_cast<double>(kMaxNodes))
          issues_.add(lineRef(line),
                      "DIMENSION must be a whole number in [2, " + std::to_string(kMaxNodes) + "]");
        else
          dimension_ = static_cast<std::size_t>(*v);
      }
    } else if (key == "COST_LIMIT") {
      if (const auto v = numberOf(0.0, ">= 0")) budget_ = *v;
    } else if (key == "EDGE_WEIGHT_TYPE") {
      const std::string t = upper(value);
      static const std::map<std::string, DistanceKind> kinds = {{"EUC_2D", DistanceKind::Euc2d},
                                                                {"CEIL_2D", DistanceKind::Ceil2d},
                                                                {"ATT", DistanceKind::Att},
                                                                {"GEO", DistanceKind::Geo},
                                                                {"EXPLICIT", DistanceKind::Matrix}};
      const auto it = kinds.find(t);
      if (it == kinds.end())
        issues_.add(lineRef(line), "EDGE_WEIGHT_TYPE '" + value +
                                       "' is not supported (EUC_2D, CEIL_2D, ATT, GEO, EXPLICIT)");
      else
        kind_ = it->second;
    } else if (key == "EDGE_WEIGHT_FORMAT") {
      format_ = upper(value);
      format_line_ = line;
    } else if (key == "NODE_COORD_TYPE") {
      const std::string t = upper(value);
      if (t != "TWOD_COORDS" && t != "NO_COORDS")
        issues_.add(lineRef(line),
                    "NODE_COORD_TYPE '" + value + "' is not supported (TWOD_COORDS, NO_COORDS)");
    } else {
      issues_.add(lineRef(line), "unknown keyword '" + key + "'");
    }
  }

  // The data lines of a section: those up to the next keyword line.
  std::size_t dataEnd(std::size_t i) const {
    while (i < lines_.size() && !isKeywordLine(lines_[i].text)) ++i;
    return i;
  }

  std::size_t section(const std::string& key, std::size_t i, std::size_t line) {
    const std::size_t end = dataEnd(i);
    if (!dimension_ && key != "DEPOT_SECTION") {
      issues_.add(lineRef(line), key + " before DIMENSION");
      return end;
    }
    if (key == "NODE_COORD_SECTION" || key == "DISPLAY_DATA_SECTION") {
      nodeTable(key, i, end, 2, key == "NODE_COORD_SECTION" ? coords_ : display_);
    } else if (key == "NODE_SCORE_SECTION") {
      nodeTable(key, i, end, 1, scores_);
    } else if (key == "EDGE_WEIGHT_SECTION") {
      weights(i, end, line);
    } else if (key == "DEPOT_SECTION") {
      depots(i, end, line);
    } else {
      issues_.add(lineRef(line), key + " is not supported");
    }
    return end;
  }

  // Lines "i v1 .. vk", node i in 1..n, each once.
  void nodeTable(const std::string& key, std::size_t i, std::size_t end, std::size_t k,
                 std::vector<std::vector<double>>& table) {
    const std::size_t n = *dimension_;
    if (!table.empty()) issues_.add(lineRef(lines_[i - 1].number), key + " given twice");
    table.assign(n, {});
    for (; i < end; ++i) {
      const auto f = op_text::fields(lines_[i].text);
      if (f.empty()) continue;
      const std::string at = lineRef(lines_[i].number);
      if (f.size() != k + 1) {
        issues_.add(at, key + ": expected a node number and " + std::to_string(k) + " value(s)");
        continue;
      }
      const auto id = op_text::number(f[0]);
      if (!id || *id != std::floor(*id) || *id < 1.0 || *id > static_cast<double>(n)) {
        issues_.add(at, key + ": node '" + std::string(f[0]) + "' is not in 1.." + std::to_string(n));
        continue;
      }
      auto& row = table[static_cast<std::size_t>(*id) - 1];
      if (!row.empty()) issues_.add(at, key + ": node " + std::string(f[0]) + " given twice");
      row.clear();
      for (std::size_t c = 1; c <= k; ++c) {
        const auto v = op_text::number(f[c]);
        if (!v) issues_.add(at, key + ": '" + std::string(f[c]) + "' is not a number");
        row.push_back(v.value_or(0.0));
      }
    }
    for (std::size_t node = 0; node < n; ++node)
      if (table[node].empty()) {
        issues_.add(lineRef(lines_[end - 1 < lines_.size() ? end - 1 : 0].number),
                    key + ": no entry for node " + std::to_string(node + 1));
        break;
      }
  }

  void weights(std::size_t i, std::size_t end, std::size_t line) {
    for (; i < end; ++i)
      for (std::string_view s : op_text::fields(lines_[i].text)) {
        const auto v = op_text::number(s);
        if (!v || *v < 0.0) {
          issues_.add(lineRef(lines_[i].number),
                      "EDGE_WEIGHT_SECTION: '" + std::string(s) + "' is not a length >= 0");
          return;
        }
        weights_.push_back(*v);
      }
    weights_line_ = line;
  }

  void depots(std::size_t i, std::size_t end, std::size_t line) {
    bool closed = false;
    for (; i < end && !closed; ++i)
      for (std::string_view s : op_text::fields(lines_[i].text)) {
        const auto v = op_text::number(s);
        if (v && *v == -1.0) {
          closed = true;
          break;
        }
        if (!v || *v != std::floor(*v) || *v < 1.0 || (dimension_ && *v > static_cast<double>(*dimension_))) {
          issues_.add(lineRef(lines_[i].number), "DEPOT_SECTION: '" + std::string(s) + "' is not a node");
          continue;
        }
        depots_.push_back(static_cast<int>(*v));
      }
    if (!closed) issues_.add(lineRef(line), "DEPOT_SECTION must end with -1");
    depot_line_ = line;
  }

  void finish();

  std::vector<Line> lines_;
  IssueList issues_;
  OpInstance inst_;
  bool eof_ = false;
  std::optional<std::size_t> dimension_;
  std::optional<double> budget_;
  std::optional<DistanceKind> kind_;
  std::string format_;
  std::size_t format_line_ = 0, weights_line_ = 0, depot_line_ = 0;
  std::vector<std::vector<double>> coords_, display_, scores_;
  std::vector<double> weights_;
  std::vector<int> depots_;
};

void OplibParser::finish() {
  if (!dimension_) issues_.add("", "DIMENSION is missing");
  if (!budget_) issues_.add("", "COST_LIMIT is missing (an orienteering instance has a cost limit)");
  if (!kind_) issues_.add("", "EDGE_WEIGHT_TYPE is missing");
  if (!dimension_ || !kind_) return;
  const std::size_t n = *dimension_;
  if (scores_.empty()) issues_.add("", "NODE_SCORE_SECTION is missing");
  const std::vector<std::vector<double>>& xy = *kind_ == DistanceKind::Matrix ? display_ : coords_;
  if (*kind_ != DistanceKind::Matrix && coords_.empty()) issues_.add("", "NODE_COORD_SECTION is missing");
  if (*kind_ == DistanceKind::Matrix) {
    std::vector<std::pair<std::size_t, std::size_t>> order;
    if (format_.empty()) {
      issues_.add("", "EDGE_WEIGHT_FORMAT is missing (EDGE_WEIGHT_TYPE is EXPLICIT)");
    } else if (!matrixOrder(format_, n, order)) {
      issues_.add(lineRef(format_line_), "EDGE_WEIGHT_FORMAT '" + format_ + "' is not supported");
    } else if (weights_.size() != order.size()) {
      issues_.add(weights_line_ ? lineRef(weights_line_) : "",
                  "EDGE_WEIGHT_SECTION: " + format_ + " of " + std::to_string(n) + " nodes needs " +
                      std::to_string(order.size()) + " numbers, found " + std::to_string(weights_.size()));
    } else {
      const bool triangle = format_ != "FULL_MATRIX";
      inst_.matrix.assign(n * n, 0.0);
      for (std::size_t k = 0; k < order.size(); ++k) {
        const auto [a, b] = order[k];
        inst_.matrix[a * n + b] = weights_[k];
        if (triangle) inst_.matrix[b * n + a] = weights_[k];
      }
    }
  }
  if (!depots_.empty() && depots_.front() != 1)
    issues_.add(lineRef(depot_line_), "the first depot must be node 1 (the start, which becomes home)");
  if (depots_.size() > 2) issues_.add(lineRef(depot_line_), "at most two depots: the start and the end");
  inst_.end = depots_.size() == 2 ? depots_[1] : 1;
  inst_.budget = budget_.value_or(0.0);
  inst_.distance = *kind_;
  for (std::size_t i = 0; i < n && !scores_.empty(); ++i) {
    const double s = scores_[i].empty() ? 0.0 : scores_[i][0];
    if (s < 0.0)
      issues_.add("", "NODE_SCORE_SECTION: node " + std::to_string(i + 1) + " has a score below 0");
    inst_.score.push_back(s);
  }
  if (!xy.empty()) {
    for (std::size_t i = 0; i < n; ++i) {
      const double x = xy[i].size() == 2 ? xy[i][0] : 0.0, y = xy[i].size() == 2 ? xy[i][1] : 0.0;
      if (!kWaypointXYRange_m.contains(x) || !kWaypointXYRange_m.contains(y)) {
        issues_.add("", "node " + std::to_string(i + 1) +
                            ": coordinates must be within +-1e6 (the scenario's range)");
        break;
      }
      inst_.x.push_back(x);
      inst_.y.push_back(y);
    }
  }
}

}  // namespace

OpReadResult readOplibText(std::string_view text, const std::string& name) {
  return OplibParser(text, name).run();
}

}  // namespace pdm
