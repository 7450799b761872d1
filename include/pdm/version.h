// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The version of the library a program runs with.
#include "pdm/export.h"

namespace pdm::api {

// The CMake project version, "MAJOR.MINOR.PATCH": the second word of `pdm --version`.
[[nodiscard]] PDM_API const char* version() noexcept;

}  // namespace pdm::api
