// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The "fileType" and "version" keys that open every pdm file (docs/formats.md: files carry a type and a version;
// loading a newer version says so). Stateless, thread-safe.
#include <string_view>

#include "io/json_object_reader.h"

namespace pdm {

// Reads both keys of root (required when `required`, else checked only if present). Returns false when the
// rest of the document must not be read: another file type, or a version this program does not know.
bool readFileHeader(JsonObjectReader& root, std::string_view file_type, long long supported_version,
                    Presence presence);

}  // namespace pdm
