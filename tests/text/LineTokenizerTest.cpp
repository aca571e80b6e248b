// text::LineTokenizer (robot/utils/LineTokenizer.hpp): line numbers count every line, comments
// and blanks go, the two comment styles, and "file:line: ..." errors.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "utils/LineTokenizer.hpp"

using text::LineTokenizer;

namespace {
struct Seen {
  int number;
  std::string line;
  bool operator==(const Seen&) const = default;
};
std::vector<Seen> all(LineTokenizer& t) {
  std::vector<Seen> out;
  while (t.next()) out.push_back({t.number(), std::string(t.line())});
  return out;
}
}  // namespace

TEST(LineTokenizer, NumbersEveryLineAndSkipsBlankAndCommentLines) {
  LineTokenizer t("first\n\n  # a comment\n\t second  # trailing\r\nthird", "f.txt");
  EXPECT_EQ(all(t), (std::vector<Seen>{{1, "first"}, {4, "second"}, {5, "third"}}));
}

TEST(LineTokenizer, WholeLineCommentsKeepCommentCharactersInValues) {
  LineTokenizer t("; comment\n# comment\ncolour = #ff0000 ; red\n", "a.cfg", "#;", LineTokenizer::Comments::WholeLine);
  EXPECT_EQ(all(t), (std::vector<Seen>{{3, "colour = #ff0000 ; red"}}));
}

TEST(LineTokenizer, WordsAndErrorsNameTheFileAndLine) {
  LineTokenizer t("\n 1.5  push\t0 \v 4\r\n", "s.scn");
  ASSERT_TRUE(t.next());
  const auto w = t.words();
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(w[0], "1.5");
  EXPECT_EQ(w[1], "push");
  EXPECT_EQ(w[2], "0");
  EXPECT_EQ(w[3], "4");
  EXPECT_EQ(t.where(), "s.scn:2");
  EXPECT_EQ(t.error("bad robot"), "s.scn:2: bad robot");
  EXPECT_FALSE(t.next());
}

TEST(LineTokenizer, EmptyAndTrailingNewlines) {
  LineTokenizer empty("", "e");
  EXPECT_FALSE(empty.next());
  LineTokenizer t("a\n\n\n", "e");
  EXPECT_EQ(all(t), (std::vector<Seen>{{1, "a"}}));
}
