// A file that several processes write at once at fixed offsets (the point cache that the
// chunks of a job fill): opened relative to the folder, never through a symlink, sized and
// given its blocks once.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <string_view>

namespace fcd {

class Dir;

class SharedFile {
 public:
  // Opens |name| in |dir| for reading and writing, creating it when it is missing (a planted
  // symlink is removed, never followed), and sizes it to |size| bytes when it is new or of
  // another size, with its blocks reserved (posix_fallocate), so that a full disk fails now.
  // |created| says whether it was made anew. Throws fcd::Error (CannotCreate, IoError).
  SharedFile(const Dir& dir, std::string name, std::uint64_t size, bool& created);
  ~SharedFile();
  SharedFile(const SharedFile&) = delete;
  SharedFile& operator=(const SharedFile&) = delete;

  void writeAt(std::uint64_t offset, std::string_view bytes);
  // Reads |n| bytes at |offset| (fewer at the end of the file).
  std::string readAt(std::uint64_t offset, std::size_t n) const;
  void sync();
  // Whether |name| in the folder is still this file (another run may have replaced it).
  bool isCurrent() const;

 private:
  [[noreturn]] void failIo(const std::string& what, int err) const;
  const Dir& dir_;
  std::string name_;
  int fd_ = -1;
  ino_t ino_ = 0;
  dev_t dev_ = 0;
};

}  // namespace fcd
