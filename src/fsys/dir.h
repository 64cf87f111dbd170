// An output folder opened once: every file a run creates, reads, renames or removes is named
// relative to this descriptor and never through a symlink, so that a folder swapped for a
// symlink mid-run, or a symlink planted at any name, cannot send bytes elsewhere.
#pragma once

#include <sys/stat.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fcd {

class Dir {
 public:
  enum class Access { Write, Read };
  // Opens |path| (a symlink to a folder is followed here, once: that is the user naming the
  // folder). Throws fcd::Error (CannotCreate; InputMissing for Read) when it is missing or not
  // a folder, and for Write when it is read-only or not writable.
  explicit Dir(const std::string& path, Access access = Access::Write);
  ~Dir();
  Dir(const Dir&) = delete;
  Dir& operator=(const Dir&) = delete;

  int fd() const { return fd_; }
  const std::string& path() const { return path_; }
  // |name| as a path, for messages.
  std::string pathOf(const std::string& name) const;

  // lstat of |name|; nullopt when it does not exist.
  std::optional<struct stat> stat(const std::string& name) const;
  // The bytes of the regular file |name|; nullopt when it is missing or not a regular file
  // (a symlink is not followed). Throws fcd::Error (DataInvalid) past |max_bytes|.
  std::optional<std::string> read(const std::string& name,
                                  std::uint64_t max_bytes = std::uint64_t{1} << 34) const;
  // renameat within the folder; throws fcd::Error (IoError).
  void rename(const std::string& from, const std::string& to) const;
  // Removes |name| if it exists (a symlink itself, never its target); never throws.
  void remove(const std::string& name) const noexcept;
  // Makes the folder's entries (renames, removals) durable; throws fcd::Error (IoError).
  void sync() const;
  // Writes back everything written to the file system holding the folder (syncfs).
  void syncAll() const;

 private:
  std::string path_;
  int fd_ = -1;
};

// Writes |bytes| to |name| in |dir| under a temporary name, fsyncs it, renames it into place and
// fsyncs the folder: after a crash the name holds the old bytes or the new, never a mix.
void writeFileDurably(const Dir& dir, const std::string& name, std::string_view bytes);

}  // namespace fcd
