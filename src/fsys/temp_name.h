// Names of temporaries: ".<name>.tmp-<node>-<pid>-<random>". The node id tells machines, boots
// and PID namespaces apart, so that two containers sharing a folder (both PID 1) never pick the
// same name, and a run can tell whether a temporary's owner could still be alive.
#pragma once

#include <ctime>
#include <optional>
#include <string>

namespace fcd {

// 16 hex digits: a hash of the boot id, the PID namespace and the host name.
const std::string& nodeId();

// A fresh temporary name for |name| (a plain file name): unique across hosts and containers.
std::string temporaryName(const std::string& name);

struct TemporaryOwner {
  std::string target;  // the name the temporary was for
  std::string node;    // empty for the PID-only names of fcdeform 1.x
  long pid = 0;
};

// Whose temporary |name| is, or nullopt when it is not a temporary's name.
std::optional<TemporaryOwner> parseTemporaryName(const std::string& name);

// How long an untouched temporary of another node must be left alone (its owner may be alive
// there): one hour.
inline constexpr std::time_t kForeignTemporaryAge = 3600;

// Whether a temporary of |owner|, last modified at |mtime|, is left over by a run that has
// ended: on this node, its process is gone; elsewhere, it has not been written for an hour.
bool isStaleTemporary(const TemporaryOwner& owner, std::time_t mtime, std::time_t now);

}  // namespace fcd
