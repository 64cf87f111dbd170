#include "io/format.h"

#include <algorithm>

#include "fsys/path.h"

namespace fcd {

std::string encodeFrame(const FrameEncoder& encoder, const Mesh& rest, const FrameView& frame) {
  std::string bytes;
  ByteSink sink(bytes);
  encoder.encode(rest, frame, sink);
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

const FormatDescriptor* FormatRegistry::forPath(const std::string& path) const {
  return byExtension(extensionOf(path));
}

}  // namespace fcd
