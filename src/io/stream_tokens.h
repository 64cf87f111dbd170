// Reading text the way a C++ stream's operator>> reads it, so that a reader's pre-check sees
// exactly the values a library parsing with std::istream (OpenMesh's OFF and PLY readers) will
// see. A stream stops a number at the first character that cannot continue it and goes on
// from there, and once an extraction fails every later one fails too and leaves its variable
// untouched (OpenMesh then loops on uninitialised counts). So the checks here are strict: a
// token must be one whole number of the kind asked for, which is exactly the case in which the
// stream reads the same value and stops at the same place.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fcd {

// Whitespace as operator>> skips it in the classic locale.
inline bool isStreamSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

// Whitespace-separated tokens of a text, with the line (1-based) of each for messages.
class TokenCursor {
 public:
  TokenCursor(std::string_view text, std::size_t pos, int line)
      : text_(text), pos_(pos), line_(line) {}

  // The next token (empty at the end of the text). line() is then its line.
  std::string_view next();
  // What std::getline does: moves past the next '\n' (or to the end).
  void skipLine();
  // The characters from here to the end of the current line, without the '\n'.
  std::string_view restOfLine() const;

  int line() const { return line_; }
  std::size_t pos() const { return pos_; }  // just after the last token read

 private:
  std::string_view text_;
  std::size_t pos_;
  int line_;
};

// The value operator>> reads into a float from a whole token, or nullopt when the token is not
// one decimal number or its value overflows a float (the stream fails on both).
std::optional<float> streamFloat(std::string_view token);

// The value operator>> reads into an unsigned int from a token of decimal digits (a leading '+'
// allowed). nullopt for anything else: a '-' (the stream would wrap it around to a huge count),
// a fraction, or a value past 2^32 - 1 (the stream fails).
std::optional<std::uint32_t> streamUnsigned(std::string_view token);

// The value operator>> reads into an int from a whole token of decimal digits with an optional
// sign, or nullopt (not a whole number, or past the range of int).
std::optional<std::int32_t> streamInt(std::string_view token);

// |token| shortened for a message.
std::string quoted(std::string_view token);

}  // namespace fcd
