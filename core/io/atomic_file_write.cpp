// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/atomic_file_write.h"

#include <fstream>
#include <random>
#include <system_error>

namespace pdm {

std::optional<AtomicWriteFailure> writeFileAtomically(std::string_view text,
                                                      const std::filesystem::path& path) {
  using Step = AtomicWriteFailure::Step;
  // A random suffix, so that two writers of the same target never share a temporary file.
  std::random_device rd;
  const auto tmp = std::filesystem::path(path).concat(".tmp-" + std::to_string(rd()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return AtomicWriteFailure{Step::Create, "cannot create " + tmp.string()};
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      return AtomicWriteFailure{Step::Write, "cannot write " + tmp.string()};
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    return AtomicWriteFailure{Step::Replace, "cannot replace " + path.string() + ": " + ec.message()};
  }
  return std::nullopt;
}

}  // namespace pdm
