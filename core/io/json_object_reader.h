// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reads the keys of one JSON object against the rules of a file format, reporting every problem (missing
// required key, wrong type, non-finite or out-of-range number, unknown key) to an IssueList under the key's
// JSON pointer. finish() reports the keys never asked for, except "x-..." extensions, which it returns.
// Borrows the JSON value and the IssueList, which must outlive it; not thread-safe.
#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/load_issue.h"
#include "io/value_range.h"

namespace pdm {

enum class Presence { Required, Optional };

// "/a/b" + key, with '~' and '/' escaped as RFC 6901 says.
std::string jsonPointerChild(const std::string& parent, std::string_view key);
std::string jsonPointerChild(const std::string& parent, std::size_t index);

// Checks of a single value (array elements, or values found by JsonObjectReader::find).
std::optional<double> readNumber(const nlohmann::json& v, const std::string& path, IssueList& issues,
                                 ValueRange range = ValueRange::any());
std::optional<long long> readInteger(const nlohmann::json& v, const std::string& path, IssueList& issues,
                                     ValueRange range = ValueRange::any());
std::optional<std::string> readString(const nlohmann::json& v, const std::string& path, IssueList& issues);
// Reports a value that is not an array; returns whether it is one.
bool expectArray(const nlohmann::json& v, const std::string& path, IssueList& issues);
// Reports every NaN or infinite number inside v (values built in code; a parsed text cannot hold them).
void reportNonFinite(const nlohmann::json& v, const std::string& path, IssueList& issues);

class JsonObjectReader {
 public:
  // Reports "must be an object" when j is not one; every accessor then finds nothing.
  JsonObjectReader(const nlohmann::json& j, std::string path, IssueList& issues);

  [[nodiscard]] bool isObject() const { return j_->is_object(); }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string pathOf(std::string_view key) const { return jsonPointerChild(path_, key); }
  [[nodiscard]] bool has(std::string_view key) const;
  [[nodiscard]] IssueList& issues() const { return *issues_; }

  // The value of key, which becomes known; nullptr when absent (an issue when required).
  const nlohmann::json* find(std::string_view key, Presence presence);
  std::optional<double> number(std::string_view key, Presence presence, ValueRange range = ValueRange::any());
  std::optional<long long> integer(std::string_view key, Presence presence,
                                   ValueRange range = ValueRange::any());
  std::optional<unsigned long long> unsignedInteger(std::string_view key, Presence presence);
  std::optional<std::string> string(std::string_view key, Presence presence);
  std::optional<JsonObjectReader> object(std::string_view key, Presence presence);
  // The array at key; nullptr when absent or not an array (reported).
  const nlohmann::json* array(std::string_view key, Presence presence);

  // Reports every key that was not read and does not start with "x-"; returns the "x-" keys in key order.
  std::vector<std::pair<std::string, const nlohmann::json*>> finish();

 private:
  const nlohmann::json* j_;
  std::string path_;
  IssueList* issues_;
  std::set<std::string, std::less<>> known_;
};

}  // namespace pdm
