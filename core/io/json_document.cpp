// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/json_document.h"

#include <cstdio>
#include <fstream>
#include <set>
#include <system_error>
#include <vector>

#include "io/json_object_reader.h"

namespace pdm {
namespace {

std::string hexByte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", c);
  return buf;
}

// JSON text never holds raw control bytes other than tab, newline and carriage return; their presence means
// a binary file, reported before the parser produces a confusing message.
bool checkText(std::string_view text, IssueList& issues) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') {
      issues.add("", "not a JSON text: binary byte " + hexByte(c) + " at byte " + std::to_string(i));
      return false;
    }
  }
  return true;
}

bool checkDepth(std::string_view text, IssueList& issues) {
  int depth = 0;
  bool in_string = false;
  bool escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDocumentDepth) {
        issues.add("", "nesting deeper than " + std::to_string(kMaxDocumentDepth) + " levels at byte " +
                           std::to_string(i));
        return false;
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return true;
}

// nlohmann keeps the last of duplicate keys silently; a mission file with two "reward" keys is a mistake
// worth naming. The parser callback tracks the path of the object being read.
class DuplicateKeyFinder {
 public:
  explicit DuplicateKeyFinder(IssueList& issues) : issues_(&issues) {}

  bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start:
        countArrayElement();
        frames_.push_back({event == E::object_start, {}, {}, -1});
        break;
      case E::object_end:
      case E::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
      case E::key: {
        if (frames_.empty()) break;
        auto& top = frames_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second)
          issues_->add(jsonPointerChild(currentPath(), top.key), "duplicate key");
        break;
      }
      case E::value:
        countArrayElement();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool is_object;
    std::set<std::string> keys;
    std::string key;
    long long index;
  };
  void countArrayElement() {
    if (!frames_.empty() && !frames_.back().is_object) ++frames_.back().index;
  }
  // The path of the innermost open container.
  std::string currentPath() const {
    std::string path;
    for (std::size_t i = 0; i + 1 < frames_.size(); ++i)
      path = frames_[i].is_object ? jsonPointerChild(path, frames_[i].key)
                                  : jsonPointerChild(path, static_cast<std::size_t>(frames_[i].index));
    return path;
  }

  IssueList* issues_;
  std::vector<Frame> frames_;
};

std::pair<std::size_t, std::size_t> lineColumn(std::string_view text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

// "[json.exception.parse_error.101] parse error at line 1, column 7: syntax error ..." -> "syntax error ...".
std::string parserReason(const std::string& what) {
  const auto col = what.find("column ");
  const auto colon = what.find(": ", col == std::string::npos ? 0 : col);
  if (colon != std::string::npos) return what.substr(colon + 2);
  const auto bracket = what.find("] ");
  return bracket == std::string::npos ? what : what.substr(bracket + 2);
}

}  // namespace

std::optional<nlohmann::json> parseJsonDocument(std::string_view text, IssueList& issues) {
  if (text.size() > kMaxDocumentBytes) {
    issues.add("", "input is larger than 16 MiB (" + std::to_string(text.size()) + " bytes)");
    return std::nullopt;
  }
  if (!checkText(text, issues) || !checkDepth(text, issues)) return std::nullopt;
  IssueList duplicates;
  try {
    DuplicateKeyFinder finder(duplicates);
    nlohmann::json j = nlohmann::json::parse(text.begin(), text.end(), std::ref(finder), true, false);
    if (!duplicates.empty()) {
      issues.append(duplicates.take());
      return std::nullopt;
    }
    return j;
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t byte = e.byte > 0 ? e.byte - 1 : 0;
    const auto [line, col] = lineColumn(text, byte);
    issues.add("", "parse error at byte " + std::to_string(byte) + " (line " + std::to_string(line) +
                       ", column " + std::to_string(col) + "): " + parserReason(e.what()));
  } catch (const nlohmann::json::out_of_range& e) {
    // Number overflow ("1e999"): the message quotes the literal, which locates it.
    const std::string what = e.what();
    const auto q1 = what.find('\'');
    const auto q2 = what.rfind('\'');
    std::string where;
    if (q1 != std::string::npos && q2 > q1) {
      const auto pos = text.find(std::string_view(what).substr(q1 + 1, q2 - q1 - 1));
      if (pos != std::string_view::npos) where = " at byte " + std::to_string(pos);
    }
    issues.add("", "number out of range" + where + ": " + parserReason(what) +
                       " (numbers must be finite; NaN and infinities are rejected)");
  } catch (const nlohmann::json::exception& e) {
    issues.add("", std::string("invalid JSON: ") + parserReason(e.what()));
  }
  return std::nullopt;
}

std::optional<std::string> readDocumentFile(const std::filesystem::path& path, IssueList& issues) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    issues.add("", "cannot read " + path.string() + ": no such file");
    return std::nullopt;
  }
  if (!std::filesystem::is_regular_file(status)) {
    issues.add("", "cannot read " + path.string() + ": not a regular file");
    return std::nullopt;
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxDocumentBytes) {
    issues.add("", "input is larger than 16 MiB (" + std::to_string(size) + " bytes)");
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    issues.add("", "cannot read " + path.string() + ": permission denied or unreadable");
    return std::nullopt;
  }
  // Read in chunks and stop one byte past the limit: the file may have grown since file_size().
  std::string text;
  char chunk[65536];
  while (in && text.size() <= kMaxDocumentBytes) {
    in.read(chunk, sizeof chunk);
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) {
    issues.add("", "cannot read " + path.string() + ": read error");
    return std::nullopt;
  }
  if (text.size() > kMaxDocumentBytes) {
    issues.add("", "input is larger than 16 MiB");
    return std::nullopt;
  }
  return text;
}

}  // namespace pdm
