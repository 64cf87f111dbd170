// An exclusive flock on a folder (no lock file is left behind): what serialises the chunks of
// a job that read and append to its journal, rename frames into place or complete a shared
// file. flock() locks an open file description, so each lock opens the folder anew; two locks
// in one process exclude each other like two processes do.
#pragma once

namespace fcd {

class Dir;

class FolderLock {
 public:
  // Blocks until the lock is held. Throws fcd::Error (IoError).
  explicit FolderLock(const Dir& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_;
};

}  // namespace fcd
