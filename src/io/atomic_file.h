// Output files appear whole or not at all: bytes go to a temporary name in the same folder
// (".<name>.tmp-<pid>"), which is renamed over the final name once complete.
#pragma once

#include <string>
#include <string_view>

namespace fcd {

// The temporary name used for |final_path|.
std::string temporaryPathFor(const std::string& final_path);

// A file written under its temporary name and renamed into place by commit(); destroyed
// without commit() (an error, an exception on the way), it removes the temporary. Errors as
// for writeFileAtomic.
class AtomicFile {
 public:
  explicit AtomicFile(std::string final_path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  void write(std::string_view bytes);
  void commit();

 private:
  [[noreturn]] void failed(const char* what, int err);
  std::string final_, tmp_;
  int fd_ = -1;
};

// Writes |bytes| to |final_path| atomically. Throws fcd::Error: CannotCreate (73) when the
// temporary cannot be created, IoError (74) when writing or renaming fails (disk full, ...);
// the temporary is removed in both cases.
void writeFileAtomic(const std::string& final_path, std::string_view bytes);

}  // namespace fcd
