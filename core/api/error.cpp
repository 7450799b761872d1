// SPDX-License-Identifier: GPL-3.0-or-later
// The error types' out-of-line members: their key functions, so that each type's typeinfo lives once, in the
// library, and a catch in a program linked against the shared library matches it.
#include "pdm/error.h"

namespace pdm {
namespace {

std::string located(const std::string& where, const std::string& message) {
  return where.empty() ? message : where + ": " + message;
}

std::string issuesText(const std::string& source, const std::vector<InputIssue>& issues) {
  std::string text;
  for (const InputIssue& i : issues) {
    if (!text.empty()) text += "\n";
    if (!source.empty()) text += source + ": ";
    text += located(i.path, i.message);
  }
  return text.empty() ? (source.empty() ? "invalid input" : source + ": invalid input") : text;
}

}  // namespace

Error::~Error() = default;

ConfigurationError::ConfigurationError(const std::string& message, std::string where)
    : std::invalid_argument(message), Error(std::move(where)) {}
ConfigurationError::~ConfigurationError() = default;

InputError::InputError(std::string source, std::vector<InputIssue> issues)
    : std::invalid_argument(issuesText(source, issues)),
      Error(issues.empty() ? std::string() : issues.front().path),
      source_(std::move(source)),
      issues_(std::move(issues)) {}
InputError::~InputError() = default;

FileError::FileError(const std::string& message, std::string path)
    : std::runtime_error(message), Error(std::move(path)) {}
FileError::~FileError() = default;

Cancelled::Cancelled(const std::string& message) : std::runtime_error(message), Error("") {}
Cancelled::~Cancelled() = default;

}  // namespace pdm
