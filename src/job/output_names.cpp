#include "job/output_names.h"

#include "core/error.h"
#include "core/frame_number.h"

namespace fcd {

namespace {

[[noreturn]] void badPattern(const std::string& pattern, const std::string& why) {
  fail(ErrorKind::Usage, "--name " + pattern, why);
}

std::string expand(const std::string& pattern, const std::string& stem, double frame,
                   const std::string& ext, bool decimals) {
  std::string out;
  for (size_t i = 0; i < pattern.size(); ++i) {
    const char c = pattern[i];
    if (c == '\0') badPattern("(NUL)", "the name contains a NUL byte");
    if (c != '{') {
      if (c == '}') badPattern(pattern, "unmatched '}'");
      out += c;
      continue;
    }
    const size_t close = pattern.find('}', i);
    if (close == std::string::npos) badPattern(pattern, "unmatched '{'");
    const std::string field = pattern.substr(i + 1, close - i - 1);
    i = close;
    if (field == "stem") {
      out += stem;
    } else if (field == "ext") {
      out += ext;
    } else if (field == "frame") {
      out += frameName(frame, 0, decimals);
    } else if (field.size() == 8 && field.compare(0, 7, "frame:0") == 0 && field[7] >= '1' &&
               field[7] <= '9') {
      out += frameName(frame, field[7] - '0', decimals);
    } else {
      badPattern(pattern, "unknown field {" + field + "} (use {stem}, {frame}, {frame:04}, {ext})");
    }
  }
  if (out.empty() || out == "." || out == ".." || out.find('/') != std::string::npos ||
      out.find('\\') != std::string::npos)
    badPattern(pattern, "the name must be a plain file name inside the output folder");
  return out;
}

}  // namespace

void checkNamePattern(const std::string& pattern) {
  (void)expand(pattern, "stem", 1, "obj", false);
}

std::string expandNamePattern(const std::string& pattern, const std::string& stem, double frame,
                              const std::string& ext, bool decimals) {
  return expand(pattern, stem, frame, ext, decimals);
}

bool patternNamesFrame(const std::string& pattern) {
  return pattern.find("{frame") != std::string::npos;
}

void checkNotReserved(const std::string& name, const std::string& pattern) {
  auto ends = [&](const std::string& suffix) {
    return name.size() >= suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends(".manifest.json") || ends(".journal") || ends(".partial") ||
      name.find(".tmp-") != std::string::npos)
    badPattern(pattern, "'" + name +
                            "' is a name fcdeform keeps for its manifests, journals and "
                            "temporaries; choose another");
}

std::string defaultNamePattern(bool sequence) {
  return sequence ? "{stem}.{ext}" : "{stem}.{frame:04}.{ext}";
}

}  // namespace fcd
