// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/json_object_reader.h"

#include <cmath>
#include <limits>

namespace pdm {
namespace {

std::string found(const nlohmann::json& v) {
  return std::string(" (found ") + v.type_name() + ")";
}

}  // namespace

std::string jsonPointerChild(const std::string& parent, std::string_view key) {
  std::string out = parent;
  out.reserve(parent.size() + key.size() + 1);
  out += '/';
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string jsonPointerChild(const std::string& parent, std::size_t index) {
  return parent + "/" + std::to_string(index);
}

std::optional<double> readNumber(const nlohmann::json& v, const std::string& path, IssueList& issues,
                                 ValueRange range) {
  if (!v.is_number()) {
    issues.add(path, "must be a number" + found(v));
    return std::nullopt;
  }
  const double d = v.get<double>();
  if (!std::isfinite(d)) {
    issues.add(path, "must be finite (NaN and infinities are rejected)");
    return std::nullopt;
  }
  if (!range.contains(d)) {
    issues.add(path, range.describe());
    return std::nullopt;
  }
  return d;
}

std::optional<long long> readInteger(const nlohmann::json& v, const std::string& path, IssueList& issues,
                                     ValueRange range) {
  long long i = 0;
  if (v.is_number_unsigned()) {
    const auto u = v.get<unsigned long long>();
    if (u > static_cast<unsigned long long>(std::numeric_limits<long long>::max())) {
      issues.add(path, "integer is too large");
      return std::nullopt;
    }
    i = static_cast<long long>(u);
  } else if (v.is_number_integer()) {
    i = v.get<long long>();
  } else {
    issues.add(path, "must be an integer" + found(v));
    return std::nullopt;
  }
  if (!range.contains(static_cast<double>(i))) {
    issues.add(path, range.describe());
    return std::nullopt;
  }
  return i;
}

std::optional<std::string> readString(const nlohmann::json& v, const std::string& path, IssueList& issues) {
  if (!v.is_string()) {
    issues.add(path, "must be a string" + found(v));
    return std::nullopt;
  }
  return v.get<std::string>();
}

bool expectArray(const nlohmann::json& v, const std::string& path, IssueList& issues) {
  if (v.is_array()) return true;
  issues.add(path, "must be an array" + found(v));
  return false;
}

void reportNonFinite(const nlohmann::json& v, const std::string& path, IssueList& issues) {
  if (v.is_number_float()) {
    if (!std::isfinite(v.get<double>())) issues.add(path, "must be finite (NaN and infinities are rejected)");
  } else if (v.is_object()) {
    for (const auto& [k, child] : v.items()) reportNonFinite(child, jsonPointerChild(path, k), issues);
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) reportNonFinite(v[i], jsonPointerChild(path, i), issues);
  }
}

JsonObjectReader::JsonObjectReader(const nlohmann::json& j, std::string path, IssueList& issues)
    : j_(&j), path_(std::move(path)), issues_(&issues) {
  if (!j.is_object()) issues.add(path_, "must be an object" + found(j));
}

bool JsonObjectReader::has(std::string_view key) const {
  return j_->is_object() && j_->find(key) != j_->end();
}

const nlohmann::json* JsonObjectReader::find(std::string_view key, Presence presence) {
  if (!j_->is_object()) return nullptr;
  known_.emplace(key);
  const auto it = j_->find(key);
  if (it == j_->end()) {
    if (presence == Presence::Required) issues_->add(pathOf(key), "required key missing");
    return nullptr;
  }
  return &*it;
}

std::optional<double> JsonObjectReader::number(std::string_view key, Presence presence, ValueRange range) {
  const auto* v = find(key, presence);
  return v ? readNumber(*v, pathOf(key), *issues_, range) : std::nullopt;
}

std::optional<long long> JsonObjectReader::integer(std::string_view key, Presence presence,
                                                   ValueRange range) {
  const auto* v = find(key, presence);
  return v ? readInteger(*v, pathOf(key), *issues_, range) : std::nullopt;
}

std::optional<unsigned long long> JsonObjectReader::unsignedInteger(std::string_view key, Presence presence) {
  const auto* v = find(key, presence);
  if (!v) return std::nullopt;
  if (v->is_number_unsigned()) return v->get<unsigned long long>();
  if (v->is_number_integer())
    issues_->add(pathOf(key), "must be a non-negative integer");
  else
    issues_->add(pathOf(key), "must be a non-negative integer" + found(*v));
  return std::nullopt;
}

std::optional<std::string> JsonObjectReader::string(std::string_view key, Presence presence) {
  const auto* v = find(key, presence);
  return v ? readString(*v, pathOf(key), *issues_) : std::nullopt;
}

std::optional<JsonObjectReader> JsonObjectReader::object(std::string_view key, Presence presence) {
  const auto* v = find(key, presence);
  if (!v) return std::nullopt;
  JsonObjectReader r(*v, pathOf(key), *issues_);
  if (!r.isObject()) return std::nullopt;
  return r;
}

const nlohmann::json* JsonObjectReader::array(std::string_view key, Presence presence) {
  const auto* v = find(key, presence);
  if (!v) return nullptr;
  return expectArray(*v, pathOf(key), *issues_) ? v : nullptr;
}

std::vector<std::pair<std::string, const nlohmann::json*>> JsonObjectReader::finish() {
  std::vector<std::pair<std::string, const nlohmann::json*>> extensions;
  if (!j_->is_object()) return extensions;
  for (const auto& [key, value] : j_->items()) {
    if (known_.count(key)) continue;
    if (key.rfind("x-", 0) == 0) {
      reportNonFinite(value, pathOf(key), *issues_);
      extensions.emplace_back(key, &value);
    } else {
      issues_->add(pathOf(key), "unknown key (only keys starting with \"x-\" may be added)");
    }
  }
  return extensions;
}

}  // namespace pdm
