#include "io/stream_tokens.h"

#include <gtest/gtest.h>

#include <sstream>

namespace fcd {
namespace {

const char* const kTokens[] = {
    "0",
    "-0",
    "+5",
    "007",
    "1.5",
    ".5",
    "5.",
    "1e5",
    "1E+5",
    "1e-50",
    "1e39",
    "-1e39",
    "3.4028235e38",
    "3.4028236e38",
    "1e",
    "1e+",
    ".",
    "-",
    "+",
    "nan",
    "inf",
    "0x10",
    "1,5",
    "1.5x",
    "--1",
    "+-1",
    "-1",
    "4294967295",
    "4294967296",
    "-4294967295",
    "2147483647",
    "2147483648",
    "-2147483648",
    "-2147483649",
    "12abc",
    "",
    "1.2.3",
    "1e5.5",
};

// What operator>> does with |token| followed by a blank: the value, if it reads the whole token
// without failing.
template <typename T>
std::optional<T> whole(const std::string& token) {
  std::istringstream in(token + " ");
  T v{};
  in >> v;
  if (in.fail() || in.peek() != ' ') return std::nullopt;
  return v;
}

TEST(StreamTokens, NumbersAreWhatOperatorExtractionReads) {
  for (const std::string token : kTokens) {
    SCOPED_TRACE("'" + token + "'");
    EXPECT_EQ(streamFloat(token), whole<float>(token));
    EXPECT_EQ(streamInt(token), whole<int>(token));
    // The one difference, on purpose: the stream wraps "-1" around to 4294967295.
    const std::optional<unsigned> u = whole<unsigned>(token);
    EXPECT_EQ(streamUnsigned(token), token.starts_with('-') ? std::nullopt : u);
  }
}

TEST(StreamTokens, TokensAndLinesAreTheStreamsToo) {
  TokenCursor in("a\v b\f\r\nc  \n\n d", 0, 1);
  EXPECT_EQ(in.next(), "a");
  EXPECT_EQ(in.next(), "b");
  EXPECT_EQ(in.line(), 1);
  EXPECT_EQ(in.restOfLine(), "\f\r");
  EXPECT_EQ(in.next(), "c");
  EXPECT_EQ(in.line(), 2);
  in.skipLine();
  EXPECT_EQ(in.line(), 3);
  EXPECT_EQ(in.next(), "d");
  EXPECT_EQ(in.line(), 4);
  EXPECT_EQ(in.next(), "");
}

}  // namespace
}  // namespace fcd
