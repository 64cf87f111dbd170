// Output files appear whole or not at all: bytes go to a temporary name in the same folder
// (temp_name.h), created with O_EXCL | O_NOFOLLOW relative to the folder's descriptor, and
// renamed over the final name once complete. rename() replaces a symlink at the final name
// itself; nothing is ever written through one.
#pragma once

#include <string>
#include <string_view>

namespace fcd {

class Dir;

class AtomicFile {
 public:
  // Creates the temporary for |name| in |dir|. Throws fcd::Error (CannotCreate).
  AtomicFile(const Dir& dir, std::string name);
  // Removes the temporary unless it was published.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Throws fcd::Error (IoError: disk full, file-size limit), removing the temporary.
  void write(std::string_view bytes);
  // Closes the temporary, after an fsync when |durable|. Throws fcd::Error (IoError).
  void close(bool durable = false);
  // Renames the closed temporary over the final name. Throws fcd::Error (IoError).
  void publish();
  const std::string& name() const { return name_; }

 private:
  [[noreturn]] void failed(const char* what, int err);
  const Dir& dir_;
  std::string name_, tmp_;
  int fd_ = -1;
};

// Writes |bytes| to |path| atomically (in the folder |path| names). Throws fcd::Error:
// CannotCreate (73) when the temporary cannot be created, IoError (74) when writing or renaming
// fails; the temporary is removed in both cases.
void writeFileAtomic(const std::string& path, std::string_view bytes);

}  // namespace fcd
