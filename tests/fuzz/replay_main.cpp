// SPDX-License-Identifier: GPL-3.0-or-later
// fuzz replay: feeds every file of the given directories to one fuzz target's LLVMFuzzerTestOneInput, as
// libFuzzer does when given files, so a normal (gcc) build keeps the seed corpora and every crash or hang
// input found by fuzzing as a test. Directories are read when the test runs, so adding an input is dropping
// a file in a folder. Files whose name starts with '.' (placeholders that keep a folder in git) are left
// out. Exit 0 when every input was handled; a missing directory or no input at all is a failure.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::vector<std::filesystem::path> inputsOf(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().filename().string().front() != '.')
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());  // a stable order, so a failure names the same input each run
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s DIRECTORY...\n", argv[0]);
    return 2;
  }
  std::size_t total = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path dir = argv[i];
    if (!std::filesystem::is_directory(dir)) {
      std::fprintf(stderr, "replay: %s is not a directory\n", dir.c_str());
      return 2;
    }
    const auto files = inputsOf(dir);
    for (const auto& file : files) {
      std::ifstream in(file, std::ios::binary);
      const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      std::fprintf(stderr, "replay: %s (%zu bytes)\n", file.c_str(), bytes.size());
      // A non-null pointer even for an empty file, as libFuzzer passes.
      static const std::uint8_t kEmpty = 0;
      LLVMFuzzerTestOneInput(bytes.empty() ? &kEmpty : reinterpret_cast<const std::uint8_t*>(bytes.data()),
                             bytes.size());
    }
    std::printf("replay: %zu inputs from %s\n", files.size(), dir.c_str());
    total += files.size();
  }
  std::printf("replay: %zu inputs in all\n", total);
  return total > 0 ? 0 : 1;
}
