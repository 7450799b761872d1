// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The errors the core throws, one hierarchy: catch pdm::Error for all of them, or a standard exception
// (std::exception at a program's edge; std::invalid_argument for the configuration and input errors, which
// the core threw before this hierarchy existed). where() names what is wrong: an option or parameter name, a
// JSON pointer into a file, or a file path; "" when the error concerns nothing more specific. Outcomes (a
// route that does not get home, a failed flight) are data in the reports, never exceptions. Immutable values.
#include <stdexcept>
#include <string>
#include <vector>

#include "pdm/export.h"

namespace pdm {

// The common base. Not a std::exception itself (each concrete error is exactly one, so that
// catch (const std::exception&) stays unambiguous); what() is the full message, where() included.
class PDM_API Error {
 public:
  Error(const Error&) = default;
  Error& operator=(const Error&) = default;
  virtual ~Error();
  [[nodiscard]] virtual const char* what() const noexcept = 0;
  [[nodiscard]] const std::string& where() const noexcept { return where_; }

 protected:
  explicit Error(std::string where) : where_(std::move(where)) {}

 private:
  std::string where_;
};

// A value given in code or on a command line breaks a rule: an unknown planner, a parameter out of range, an
// options struct that fails validate(). where(): the option or parameter name.
class PDM_API ConfigurationError : public std::invalid_argument, public Error {
 public:
  // `message` names the option and the rule (it is what()); `where` the option alone, for programs.
  explicit ConfigurationError(const std::string& message, std::string where = "");
  ~ConfigurationError() override;
  [[nodiscard]] const char* what() const noexcept override { return std::invalid_argument::what(); }
};

// One problem of a document (a scenario file, a runs.csv): the JSON pointer or "line N" and the rule.
struct PDM_API InputIssue {
  std::string path;
  std::string message;
};

// A document is not valid: every problem found, each with its JSON pointer (docs/formats.md#scenario-files-pdm-scenario-version-1).
// where(): the first problem's pointer; what(): "SOURCE: POINTER: RULE", one line per problem.
class PDM_API InputError : public std::invalid_argument, public Error {
 public:
  // `source` (a file name, may be empty) prefixes every line of what().
  InputError(std::string source, std::vector<InputIssue> issues);
  ~InputError() override;
  [[nodiscard]] const char* what() const noexcept override { return std::invalid_argument::what(); }
  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  [[nodiscard]] const std::vector<InputIssue>& issues() const noexcept { return issues_; }

 private:
  std::string source_;
  std::vector<InputIssue> issues_;
};

// A file cannot be read or written (missing directory, permissions, disk full). where(): the path.
class PDM_API FileError : public std::runtime_error, public Error {
 public:
  // `message` (what()) names the path and the reason.
  FileError(const std::string& message, std::string path);
  ~FileError() override;
  [[nodiscard]] const char* what() const noexcept override { return std::runtime_error::what(); }
};

// Long work was cancelled before it had a result to give (a flight given up half-way). A cancelled plan is
// not an error: it returns its best route so far with termination Cancelled.
class PDM_API Cancelled : public std::runtime_error, public Error {
 public:
  explicit Cancelled(const std::string& message);
  ~Cancelled() override;
  [[nodiscard]] const char* what() const noexcept override { return std::runtime_error::what(); }
};

}  // namespace pdm
