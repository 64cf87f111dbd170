// Warnings and notes from the library travel through a sink the caller passes in, never through
// a global, so that parallel work and tests see only their own messages.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

namespace fcd {

class Diagnostics {
 public:
  using Sink = std::function<void(const std::string&)>;

  Diagnostics() = default;
  explicit Diagnostics(Sink sink) : sink_(std::move(sink)) {}

  // Reports |message| once: a repeated identical warning is dropped.
  void warn(const std::string& message) {
    if (!seen_.insert(message).second) return;
    warnings_.push_back(message);
    if (sink_) sink_(message);
  }

  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  Sink sink_;
  std::set<std::string> seen_;
  std::vector<std::string> warnings_;
};

}  // namespace fcd
