// The content checksum of manifests: XXH64 (seed 0) as 16 hex digits, as `xxhsum -H1` prints it.
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace fcd {

class MappedFile;

std::string checksumHex(std::string_view data);
// The same of a mapped file's bytes, summed from copies of its pieces (MappedFile::copy): on
// this kind of virtual machine each page of a mapping costs a fault the first time it is read.
std::string checksumHex(const MappedFile& file);

// The same checksum over bytes that arrive in pieces.
class Checksum {
 public:
  Checksum();
  ~Checksum();
  Checksum(const Checksum&) = delete;
  Checksum& operator=(const Checksum&) = delete;
  void update(std::string_view bytes);
  std::string hex() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace fcd
