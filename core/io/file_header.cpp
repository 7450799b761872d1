// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/file_header.h"

#include <string>

namespace pdm {

bool readFileHeader(JsonObjectReader& root, std::string_view file_type, long long supported_version,
                    Presence presence) {
  bool readable = true;
  if (auto type = root.string("fileType", presence); type && *type != file_type) {
    root.issues().add(root.pathOf("fileType"),
                      "must be \"" + std::string(file_type) + "\" (found \"" + *type + "\")");
    readable = false;
  }
  if (auto version = root.integer("version", presence)) {
    if (*version > supported_version) {
      root.issues().add(root.pathOf("version"), "version " + std::to_string(*version) +
                                                    " is newer than this program supports (" +
                                                    std::to_string(supported_version) + ")");
      readable = false;
    } else if (*version < 1) {
      root.issues().add(root.pathOf("version"),
                        "must be a version >= 1 (found " + std::to_string(*version) + ")");
      readable = false;
    }
  }
  return readable;
}

}  // namespace pdm
