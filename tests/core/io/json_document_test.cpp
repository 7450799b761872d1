// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/json_document.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io_test_support.h"

namespace pdm {
namespace {

using test::describe;

std::vector<LoadIssue> issuesOf(std::string_view text) {
  IssueList issues;
  const auto j = parseJsonDocument(text, issues);
  auto out = issues.take();
  EXPECT_EQ(j.has_value(), out.empty()) << describe(out);
  return out;
}

std::string nested(int depth) {
  return std::string(depth, '[') + std::string(depth, ']');
}

TEST(JsonDocument, ParsesAValidDocument) {
  IssueList issues;
  const auto j = parseJsonDocument(R"({"a": [1, 2.5, "x"], "b": {"c": null}})", issues);
  ASSERT_TRUE(j.has_value());
  EXPECT_EQ((*j)["a"][1], 2.5);
  EXPECT_TRUE(issues.empty());
}

TEST(JsonDocument, AcceptsNestingOf64Levels) {
  EXPECT_TRUE(issuesOf(nested(kMaxDocumentDepth)).empty());
}

TEST(JsonDocument, RejectsNestingOf65LevelsBeforeParsing) {
  const auto issues = issuesOf(nested(kMaxDocumentDepth + 1));
  ASSERT_EQ(issues.size(), 1u) << describe(issues);
  EXPECT_EQ(issues[0].message, "nesting deeper than 64 levels at byte 64");
}

TEST(JsonDocument, RejectsHundredThousandOpenBracketsWithoutCrashing) {
  const auto issues = issuesOf(std::string(100000, '['));
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_NE(issues[0].message.find("nesting deeper than 64"), std::string::npos);
  EXPECT_FALSE(issuesOf(std::string(100000, '{')).empty());
}

TEST(JsonDocument, BracketsInsideStringsDoNotCountAsNesting) {
  const std::string deep_text = "\"" + std::string(1000, '[') + "\\\"" + std::string(1000, '{') + "\"";
  EXPECT_TRUE(issuesOf("{\"s\": " + deep_text + "}").empty());
  // An escaped quote does not end the string: the brackets after it are still inside it.
  EXPECT_TRUE(
      issuesOf(R"({"s": "\"[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[["})").empty());
}

TEST(JsonDocument, ReportsParseErrorsWithBytePosition) {
  const auto issues = issuesOf("{\"a\": 1,\n \"b\": }");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].path, "");
  EXPECT_NE(issues[0].message.find("parse error at byte 15 (line 2, column 7)"), std::string::npos)
      << issues[0].message;
}

TEST(JsonDocument, TruncatedDocumentIsAParseError) {
  const auto issues = issuesOf(R"({"a": [1, 2)");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_NE(issues[0].message.find("parse error at byte"), std::string::npos) << issues[0].message;
}

TEST(JsonDocument, RejectsNanAndInfinityLiterals) {
  for (const char* text : {R"({"a": NaN})", R"({"a": Infinity})", R"({"a": -Infinity})", R"({"a": nan})"}) {
    const auto issues = issuesOf(text);
    ASSERT_EQ(issues.size(), 1u) << text;
    EXPECT_NE(issues[0].message.find("parse error"), std::string::npos) << issues[0].message;
  }
}

TEST(JsonDocument, RejectsNumbersThatOverflowToInfinity) {
  for (const char* text : {R"({"a": 1e999})", R"({"a": [0, -1e999]})"}) {
    const auto issues = issuesOf(text);
    ASSERT_EQ(issues.size(), 1u) << text;
    EXPECT_NE(issues[0].message.find("number out of range at byte"), std::string::npos) << issues[0].message;
    EXPECT_NE(issues[0].message.find("finite"), std::string::npos) << issues[0].message;
  }
}

TEST(JsonDocument, RejectsBinaryData) {
  std::string binary = "{\"a\": 1}";
  binary[3] = '\0';
  const auto issues = issuesOf(binary);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].message, "not a JSON text: binary byte 0x00 at byte 3");
  std::string png = "\x89PNG\r\n\x1a\n";
  EXPECT_NE(issuesOf(png).at(0).message.find("binary byte 0x1a"), std::string::npos);
}

TEST(JsonDocument, RejectsInvalidUtf8) {
  const auto issues = issuesOf("{\"a\": \"\xff\xfe\"}");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_NE(issues[0].message.find("parse error"), std::string::npos);
}

TEST(JsonDocument, RejectsInputOver16MiB) {
  std::string big(kMaxDocumentBytes + 1, ' ');
  big[0] = '{';
  big.back() = '}';
  const auto issues = issuesOf(big);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_NE(issues[0].message.find("larger than 16 MiB"), std::string::npos);
}

TEST(JsonDocument, ReportsDuplicateKeysWithTheirPath) {
  const auto issues = issuesOf(R"({"a": {"b": 1, "b": 2}, "list": [{"k": 1}, {"k": 1, "k": 2}], "a": 3})");
  EXPECT_ISSUE(issues, "/a/b", "duplicate key");
  EXPECT_ISSUE(issues, "/list/1/k", "duplicate key");
  EXPECT_ISSUE(issues, "/a", "duplicate key");
  EXPECT_EQ(issues.size(), 3u) << describe(issues);
}

TEST(JsonDocument, EmptyTextIsAParseError) {
  EXPECT_FALSE(issuesOf("").empty());
  EXPECT_FALSE(issuesOf("   \n").empty());
}

TEST(JsonDocument, ReadsAFileAndRejectsMissingFilesAndDirectories) {
  IssueList issues;
  EXPECT_TRUE(readDocumentFile(test::kSourceDir / "scenarios" / "paper-07wp.json", issues).has_value());
  EXPECT_TRUE(issues.empty());
  EXPECT_FALSE(readDocumentFile(test::kDataDir / "no_such_file.json", issues).has_value());
  EXPECT_FALSE(readDocumentFile(test::kDataDir, issues).has_value());
  const auto all = issues.take();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NE(all[0].message.find("no such file"), std::string::npos);
  EXPECT_NE(all[1].message.find("not a regular file"), std::string::npos);
}

TEST(JsonDocument, RejectsAFileOver16MiBWithoutReadingIt) {
  const auto path =
      std::filesystem::temp_directory_path() / ("pdm_big_" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream out(path, std::ios::binary);
    out.seekp(static_cast<std::streamoff>(kMaxDocumentBytes) + 10);
    out.put(' ');
  }
  IssueList issues;
  EXPECT_FALSE(readDocumentFile(path, issues).has_value());
  const auto all = issues.take();
  std::filesystem::remove(path);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_NE(all[0].message.find("larger than 16 MiB"), std::string::npos);
}

TEST(IssueList, KeepsEveryProblemInOrderAndCountsThosePastTheCap) {
  IssueList issues;
  issues.add("/a", "first");
  issues.add("/b", "second");
  EXPECT_EQ(issues.size(), 2u);
  for (std::size_t i = 0; i < IssueList::kMaxKept; ++i) issues.add("/c", "more");
  const auto all = issues.take();
  ASSERT_EQ(all.size(), IssueList::kMaxKept + 1);
  EXPECT_EQ(all[0].toString(), "/a: first");
  EXPECT_EQ(all[1].toString(), "/b: second");
  EXPECT_EQ(all.back().toString(), "2 more problems not listed");
  EXPECT_TRUE(issues.empty());
}

}  // namespace
}  // namespace pdm
