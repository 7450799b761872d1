// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// PDM_API marks what the shared library libpdmcore exports: the public API (namespace pdm::api) and the
// error types. The core is compiled with hidden visibility, so everything else stays internal to the library
// and can change without breaking programs linked against it.
#if defined(__GNUC__) || defined(__clang__)
#define PDM_API __attribute__((visibility("default")))
#else
#define PDM_API
#endif
