// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Runs the pdm binary (PDM_BINARY, set by CMake) with arguments through the shell and captures its exit
// code, stdout and stderr, for end-to-end tests.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace pdm::test {

struct PdmRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string readWholeFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `args` is appended to the command line as written (quote paths yourself if they contain spaces).
inline PdmRun runPdm(const std::string& args, const std::string& env_prefix = "") {
  static int counter = 0;
  const auto err_path = std::filesystem::temp_directory_path() /
                        ("pdm_cli_test_err_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string cmd = env_prefix + " \"" + PDM_BINARY + "\" " + args + " 2>\"" + err_path.string() + "\"";
  PdmRun r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = readWholeFile(err_path);
  std::filesystem::remove(err_path);
  return r;
}

}  // namespace pdm::test
