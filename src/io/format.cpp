#include "io/format.h"

#include <algorithm>
#include <cctype>

#include "fsys/path.h"

namespace fcd {

std::string encodeFrame(const FrameEncoder& encoder, const FrameView& frame) {
  std::string bytes;
  ByteSink sink(bytes);
  encoder.encode(frame, sink);
  sink.flush();
  return bytes;
}

void FormatRegistry::add(FormatDescriptor format) {
  formats_.push_back(std::move(format));
}

const FormatDescriptor* FormatRegistry::byName(const std::string& name) const {
  for (const FormatDescriptor& f : formats_)
    if (f.name == name) return &f;
  return nullptr;
}

const FormatDescriptor* FormatRegistry::byExtension(const std::string& extension) const {
  for (const FormatDescriptor& f : formats_)
    if (std::find(f.extensions.begin(), f.extensions.end(), extension) != f.extensions.end())
      return &f;
  return nullptr;
}

const FormatDescriptor* FormatRegistry::find(const std::string& name) const {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (const FormatDescriptor* f = byName(lower)) return f;
  return byExtension(lower);
}

std::vector<FormatOption> FormatRegistry::allOptions() const {
  std::vector<FormatOption> all;
  for (const FormatDescriptor& f : formats_)
    for (const FormatOption& o : f.options)
      if (std::none_of(all.begin(), all.end(),
                       [&](const FormatOption& a) { return a.name == o.name; }))
        all.push_back(o);
  return all;
}

std::vector<std::string> FormatRegistry::formatsWithOption(const std::string& name) const {
  std::vector<std::string> names;
  for (const FormatDescriptor& f : formats_)
    for (const FormatOption& o : f.options)
      if (o.name == name) names.push_back(f.name);
  return names;
}

const FormatDescriptor* FormatRegistry::recognise(std::string_view bytes) const {
  for (const bool guesses : {false, true})
    for (const FormatDescriptor& f : formats_)
      if (f.looks_like && f.looks_like_is_a_guess == guesses && f.looks_like(bytes)) return &f;
  return nullptr;
}

const FormatDescriptor* FormatRegistry::forPath(const std::string& path) const {
  return byExtension(extensionOf(path));
}

}  // namespace fcd
