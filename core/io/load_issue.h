// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One problem found while loading a file (docs/formats.md#scenario-files-pdm-scenario-version-1): the JSON pointer of the offending value
// ("" for the document as a whole, e.g. a parse error) and the rule it breaks. IssueList collects every
// problem of one load so that all of them are reported at once. Plain value types, not thread-safe.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace pdm {

struct LoadIssue {
  std::string path;     // JSON pointer, e.g. "/waypoints/3/airspeed_mps"; "" for the whole document
  std::string message;  // the rule, e.g. "must be > stall speed 18.2"

  // "PATH: MESSAGE", or MESSAGE alone when the issue concerns the whole document.
  [[nodiscard]] std::string toString() const { return path.empty() ? message : path + ": " + message; }
  bool operator==(const LoadIssue&) const = default;
};

// Keeps every problem of a load in the order found. Past kMaxKept problems (a 16 MiB file of bad entries)
// only the count grows, and take() appends one issue saying how many were left out.
class IssueList {
 public:
  static constexpr std::size_t kMaxKept = 1000;

  void add(std::string path, std::string message) {
    if (issues_.size() < kMaxKept)
      issues_.push_back({std::move(path), std::move(message)});
    else
      ++dropped_;
  }
  void append(const std::vector<LoadIssue>& more) {
    for (const auto& i : more) add(i.path, i.message);
  }
  [[nodiscard]] bool empty() const { return issues_.empty(); }
  [[nodiscard]] std::size_t size() const { return issues_.size() + dropped_; }
  [[nodiscard]] std::vector<LoadIssue> take() {
    std::vector<LoadIssue> out = std::move(issues_);
    if (dropped_ > 0) out.push_back({"", std::to_string(dropped_) + " more problems not listed"});
    issues_.clear();
    dropped_ = 0;
    return out;
  }

 private:
  std::vector<LoadIssue> issues_;
  std::size_t dropped_ = 0;
};

}  // namespace pdm
