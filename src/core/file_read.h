// Reading input files: only regular files, checked before they are opened, so that a FIFO or
// a device named like a mesh never blocks the run.
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <string_view>

namespace fcd {

// Throws fcd::Error (InputMissing) when |path| is missing, not a regular file or unreadable,
// and (DataInvalid) when it is larger than |max_bytes|.
void requireRegularFile(const std::string& path);
std::string readFile(const std::string& path, std::uint64_t max_bytes = 1ull << 34);

// A regular file mapped read-only (the checks and errors of readFile): its bytes cost no copy
// and no zeroed buffer, and the pages a reader is done with can be given back (release), so
// that a mesh file is never resident whole next to the mesh read from it. Should another
// process truncate the file while it is mapped, reading past the new end raises SIGBUS (as does
// a device's read error), which
// the CLI turns into one line and exit 66 (cli/signals.h; tests/farm/input_truncated.sh).
class MappedFile {
 public:
  MappedFile(const std::string& path, std::uint64_t max_bytes);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return {data_, size_}; }
  // Copies |part| (a piece of bytes()) from the file to |out| with pread; false when the file
  // no longer holds those bytes (the caller reads the mapping, which raises SIGBUS as above).
  // Reading a page of the mapping for the first time is dear on this kind of virtual machine
  // (about 3 us a 4 KB page, three times the rest of a reader's pass): the kernel's copy into
  // a buffer that stays mapped costs a fraction of that.
  bool copy(std::string_view part, char* out) const;
  // Drops the resident pages wholly inside |part| (a piece of bytes()); they read back from the
  // file if touched again.
  void release(std::string_view part) const;

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  int fd_ = -1;  // kept open for copy()
};

// All of |in| (standard input), held to |max_bytes|: throws fcd::Error (DataInvalid) naming
// |label| and the limit past it, (InputMissing) on a read error.
std::string readStream(std::istream& in, const std::string& label, std::uint64_t max_bytes);

}  // namespace fcd
