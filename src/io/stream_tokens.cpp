#include "io/stream_tokens.h"

#include <locale.h>
#include <stdlib.h>

#include <cmath>
#include <limits>

namespace fcd {

std::string_view TokenCursor::next() {
  while (pos_ < text_.size() && isStreamSpace(text_[pos_])) {
    if (text_[pos_] == '\n') ++line_;
    ++pos_;
  }
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !isStreamSpace(text_[pos_])) ++pos_;
  return text_.substr(start, pos_ - start);
}

void TokenCursor::skipLine() {
  const std::size_t nl = text_.find('\n', pos_);
  if (nl == std::string_view::npos) {
    pos_ = text_.size();
  } else {
    pos_ = nl + 1;
    ++line_;
  }
}

std::string_view TokenCursor::restOfLine() const {
  const std::size_t nl = text_.find('\n', pos_);
  return text_.substr(pos_, nl == std::string_view::npos ? std::string_view::npos : nl - pos_);
}

namespace {

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

// [+-]? (digits [. digits*] | . digits) ([eE] [+-]? digits)? and nothing else: the numbers
// operator>> reads to their end.
bool isDecimalNumber(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < s.size() && isDigit(s[i])) ++i, ++digits;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && isDigit(s[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t exponent = 0;
    while (i < s.size() && isDigit(s[i])) ++i, ++exponent;
    if (exponent == 0) return false;
  }
  return i == s.size();
}

// What libstdc++'s num_get converts with: strtof in the "C" locale, whatever the process's.
locale_t cLocale() {
  static const locale_t c = ::newlocale(LC_ALL_MASK, "C", static_cast<locale_t>(nullptr));
  return c;
}

}  // namespace

std::optional<float> streamFloat(std::string_view token) {
  if (!isDecimalNumber(token)) return std::nullopt;
  char small[64];
  std::string large;
  const char* text = small;
  if (token.size() < sizeof small) {
    token.copy(small, token.size());
    small[token.size()] = '\0';
  } else {
    large = std::string(token);
    text = large.c_str();
  }
  char* end = nullptr;
  const float v = ::strtof_l(text, &end, cLocale());
  if (end != text + token.size() || std::isinf(v)) return std::nullopt;  // overflow
  return v;
}

std::optional<std::uint32_t> streamUnsigned(std::string_view token) {
  std::size_t i = token.empty() || token[0] != '+' ? 0 : 1;
  if (i == token.size()) return std::nullopt;
  std::uint64_t v = 0;
  for (; i < token.size(); ++i) {
    if (!isDigit(token[i])) return std::nullopt;
    v = v * 10 + static_cast<std::uint64_t>(token[i] - '0');
    if (v > std::numeric_limits<std::uint32_t>::max()) return std::nullopt;
  }
  return static_cast<std::uint32_t>(v);
}

std::optional<std::int32_t> streamInt(std::string_view token) {
  const bool negative = !token.empty() && token[0] == '-';
  const std::optional<std::uint32_t> magnitude = streamUnsigned(negative ? token.substr(1) : token);
  if (!magnitude || (negative && !token.empty() && token.size() > 1 && token[1] == '+'))
    return std::nullopt;
  const std::int64_t v = negative ? -std::int64_t{*magnitude} : std::int64_t{*magnitude};
  if (v < std::numeric_limits<std::int32_t>::min() || v > std::numeric_limits<std::int32_t>::max())
    return std::nullopt;
  return static_cast<std::int32_t>(v);
}

std::string quoted(std::string_view token) {
  std::string out = "'";
  for (const char c : token.substr(0, 24)) {
    const auto u = static_cast<unsigned char>(c);
    out += u < 32 || u >= 127 ? '?' : c;
  }
  return out + (token.size() > 24 ? "...'" : "'");
}

}  // namespace fcd
