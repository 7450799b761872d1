// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The guarded way from bytes to a JSON value for every pdm file format: rejects input over 16 MiB, binary
// data, nesting deeper than 64 levels (measured before parsing, so hostile input cannot exhaust the stack),
// parse errors (with byte position), numbers that overflow to infinity and duplicate keys. Stateless
// functions, safe to call from any thread.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "io/load_issue.h"

namespace pdm {

inline constexpr std::size_t kMaxDocumentBytes = 16u * 1024u * 1024u;
inline constexpr int kMaxDocumentDepth = 64;

// The parsed document, or nothing with the reasons added to issues (paths "" = the whole document).
std::optional<nlohmann::json> parseJsonDocument(std::string_view text, IssueList& issues);

// The bytes of a regular file of at most kMaxDocumentBytes, or nothing with the reason added to issues.
std::optional<std::string> readDocumentFile(const std::filesystem::path& path, IssueList& issues);

}  // namespace pdm
