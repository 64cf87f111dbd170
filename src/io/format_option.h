// The options a format declares. The command line registers them, the manifest identity takes
// every one that changes the bytes, and `fcdeform formats` and docs/formats.md list them, so
// a format's option is declared once, in its descriptor.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace fcd {

struct FormatOption {
  std::string name;        // the flag without its dashes: "precision", "draco-bits"
  bool is_switch = false;  // a flag without a value: 0 when absent, 1 when given
  int default_value = 0;
  int min = 0, max = 1;
  std::string help;
  bool changes_bytes = true;  // false: only speed or memory depend on it
};

// Option values by name: what a run gave, or, once resolved for a format, every option of it.
class FormatOptions {
 public:
  FormatOptions() = default;
  FormatOptions(std::initializer_list<std::pair<const std::string, int>> values)
      : values_(values) {}

  void set(const std::string& name, int value) { values_[name] = value; }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  // The value of |name|; an Internal error when it is not set (a format reading an option it
  // did not declare).
  int get(const std::string& name) const;
  const std::map<std::string, int>& values() const { return values_; }

 private:
  std::map<std::string, int> values_;
};

// Every option of |declared|, with its value from |given| or its default. A value outside an
// option's range is a Usage error naming the flag.
FormatOptions resolveOptions(const std::vector<FormatOption>& declared, const FormatOptions& given);

// The manifest key of an option: "draco-bits" is "draco_bits".
std::string identityKey(const std::string& name);

}  // namespace fcd
