#include "io/format_option.h"

#include <algorithm>

#include "core/error.h"

namespace fcd {

int FormatOptions::get(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) fail(ErrorKind::Internal, "--" + name, "read but never declared");
  return it->second;
}

FormatOptions resolveOptions(const std::vector<FormatOption>& declared,
                             const FormatOptions& given) {
  FormatOptions out;
  for (const FormatOption& o : declared) {
    const int value = given.has(o.name) ? given.get(o.name) : o.default_value;
    if (value < o.min || value > o.max)
      fail(ErrorKind::Usage, "--" + o.name + " " + std::to_string(value),
           "must be from " + std::to_string(o.min) + " to " + std::to_string(o.max));
    out.set(o.name, value);
  }
  return out;
}

std::string identityKey(const std::string& name) {
  std::string key = name;
  std::replace(key.begin(), key.end(), '-', '_');
  return key;
}

}  // namespace fcd
