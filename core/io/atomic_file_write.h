// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Writes a whole file through a temporary sibling renamed over the target, so that a crash, a full disk or a
// failed write never leaves a half-written file: the target keeps its old text or gets all of the new one.
// Shared by the scenario and route writers. Stateless; safe from any thread (each call picks its own name).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace pdm {

struct AtomicWriteFailure {
  // Create: the temporary file could not be opened (e.g. no such directory); Write: writing or closing it
  // failed; Replace: the rename over the target failed. The temporary file is removed in every case.
  enum class Step { Create, Write, Replace };
  Step step = Step::Create;
  std::string message;  // "cannot create TMP", "cannot write TMP" or "cannot replace PATH: WHY"
};

// Writes `text` to `path` byte for byte; nothing on success, else where and why it failed.
[[nodiscard]] std::optional<AtomicWriteFailure> writeFileAtomically(std::string_view text,
                                                                    const std::filesystem::path& path);

}  // namespace pdm
