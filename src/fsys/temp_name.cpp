#include "fsys/temp_name.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "core/checksum.h"

namespace fcd {

namespace {

std::string firstLine(const char* path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string linkText(const char* path) {
  char buf[256];
  const ssize_t n = ::readlink(path, buf, sizeof buf);
  return n > 0 ? std::string(buf, static_cast<size_t>(n)) : std::string();
}

bool allHex(const std::string& s) {
  return s.find_first_not_of("0123456789abcdef") == std::string::npos;
}

bool allDigits(const std::string& s) {
  return !s.empty() && s.size() < 10 && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

const std::string& nodeId() {
  static const std::string id = [] {
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    return checksumHex(firstLine("/proc/sys/kernel/random/boot_id") + "/" +
                       linkText("/proc/self/ns/pid") + "/" + host);
  }();
  return id;
}

std::string temporaryName(const std::string& name) {
  static thread_local std::mt19937_64 rng{std::random_device{}()};
  char random[9];
  std::snprintf(random, sizeof random, "%08x", static_cast<unsigned>(rng() & 0xffffffffu));
  return "." + name + ".tmp-" + nodeId() + "-" + std::to_string(::getpid()) + "-" + random;
}

std::optional<TemporaryOwner> parseTemporaryName(const std::string& name) {
  const size_t at = name.rfind(".tmp-");
  if (name.size() < 2 || name[0] != '.' || at == std::string::npos || at < 2) return std::nullopt;
  TemporaryOwner owner;
  owner.target = name.substr(1, at - 1);
  const std::string rest = name.substr(at + 5);
  // fcdeform 2: <16 hex>-<pid>-<8 hex>; fcdeform 1: <pid>.
  if (allDigits(rest)) {
    owner.pid = std::stol(rest);
    return owner;
  }
  const size_t a = rest.find('-'), b = rest.rfind('-');
  if (a != 16 || b == a || rest.size() - b - 1 != 8) return std::nullopt;
  const std::string node = rest.substr(0, a), pid = rest.substr(a + 1, b - a - 1),
                    random = rest.substr(b + 1);
  if (!allHex(node) || !allDigits(pid) || !allHex(random)) return std::nullopt;
  owner.node = node;
  owner.pid = std::stol(pid);
  return owner;
}

bool isStaleTemporary(const TemporaryOwner& owner, std::time_t mtime, std::time_t now) {
  if (owner.node == nodeId())
    return owner.pid > 0 && ::kill(static_cast<pid_t>(owner.pid), 0) != 0 && errno == ESRCH;
  return now - mtime > kForeignTemporaryAge;
}

}  // namespace fcd
