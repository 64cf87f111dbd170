// A file written at byte offsets under a temporary name and renamed into place on commit:
// the storage behind the PC2 and MDD writers, whose frames each have a fixed place, so that
// the frames (or chunks of frames) of one sequence can be written in any order.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace fcd {

class PointCacheFile {
 public:
  PointCacheFile() = default;
  PointCacheFile(const PointCacheFile&) = delete;
  PointCacheFile& operator=(const PointCacheFile&) = delete;
  ~PointCacheFile() { discard(); }

  // Creates the temporary for |final_path| with |size| bytes (zeros). Throws fcd::Error
  // (CannotCreate).
  void create(const std::string& final_path, std::uint64_t size);
  // Opens |shared_path| for writing without truncating it, shared with other processes that
  // fill other frames; sizes it to |size| when it is new or of another size (and returns true
  // then). commit() only flushes it and discard() only closes it.
  bool openShared(const std::string& shared_path, std::uint64_t size);
  // Writes |bytes| at |offset|. Throws fcd::Error (IoError).
  void writeAt(std::uint64_t offset, std::string_view bytes);
  // Closes and renames the temporary over the final name. Throws fcd::Error (IoError).
  void commit();
  // Closes and removes the temporary, if any. Never throws.
  void discard() noexcept;

 private:
  void reserve(std::uint64_t size);
  [[noreturn]] void failIo(const std::string& what, int err);

  std::string final_path_, temp_path_;
  int fd_ = -1;
  bool shared_ = false;
};

}  // namespace fcd
