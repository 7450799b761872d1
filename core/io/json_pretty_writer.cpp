// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/json_pretty_writer.h"

#include <cmath>
#include <cstdint>

namespace pdm {
namespace {

constexpr std::size_t kLineWidth = 110;
constexpr int kIndent = 2;

bool isContainer(const nlohmann::ordered_json& j) {
  return j.is_object() || j.is_array();
}

std::string scalar(const nlohmann::ordered_json& j) {
  return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::string key(const std::string& k) {
  return scalar(nlohmann::ordered_json(k));
}

// One-line form with ", " and ": " separators.
void writeCompact(const nlohmann::ordered_json& j, std::string& out) {
  if (j.is_object()) {
    out += '{';
    bool first = true;
    for (const auto& [k, v] : j.items()) {
      if (!first) out += ", ";
      first = false;
      out += key(k);
      out += ": ";
      writeCompact(v, out);
    }
    out += '}';
  } else if (j.is_array()) {
    out += '[';
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (i > 0) out += ", ";
      writeCompact(j[i], out);
    }
    out += ']';
  } else {
    out += scalar(j);
  }
}

bool onlyScalars(const nlohmann::ordered_json& j) {
  for (const auto& v : j)
    if (isContainer(v)) return false;
  return true;
}

// column: where the value starts on its line.
void writePretty(const nlohmann::ordered_json& j, int indent, std::size_t column, bool root,
                 std::string& out) {
  if (!isContainer(j) || j.empty()) {
    writeCompact(j, out);
    return;
  }
  if (!root) {
    std::string line;
    writeCompact(j, line);
    if (onlyScalars(j) || column + line.size() + 1 <= kLineWidth) {
      out += line;
      return;
    }
  }
  const std::string inner(static_cast<std::size_t>(indent + kIndent), ' ');
  const bool object = j.is_object();
  out += object ? "{\n" : "[\n";
  std::size_t i = 0;
  for (const auto& [k, v] : j.items()) {
    out += inner;
    std::size_t col = inner.size();
    if (object) {
      const std::string kk = key(k) + ": ";
      out += kk;
      col += kk.size();
    }
    writePretty(v, indent + kIndent, col, false, out);
    if (++i < j.size()) out += ',';
    out += '\n';
  }
  out += std::string(static_cast<std::size_t>(indent), ' ');
  out += object ? '}' : ']';
}

}  // namespace

std::string prettyJson(const nlohmann::ordered_json& j) {
  std::string out;
  writePretty(j, 0, 0, true, out);
  out += '\n';
  return out;
}

nlohmann::ordered_json jsonNumber(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15 && !(v == 0.0 && std::signbit(v)))
    return static_cast<std::int64_t>(v);
  return v;
}

}  // namespace pdm
