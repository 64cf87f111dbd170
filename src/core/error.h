// The one error type of the fcdeform library. Every failure the library can meet is an
// fcd::Error whose kind maps one-to-one onto a process exit code; only cli/ turns it into
// a message and an exit status (core/exit_codes.h lists them all).
#pragma once

#include <stdexcept>
#include <string>

namespace fcd {

enum class ErrorKind {
  Usage = 2,          // bad command line or option value
  DataInvalid = 65,   // invalid description or mesh data (EX_DATAERR)
  InputMissing = 66,  // input missing or unreadable (EX_NOINPUT)
  Internal = 70,      // a defect in fcdeform: a state that should not arise (EX_SOFTWARE)
  OutOfMemory = 71,   // an allocation failed (EX_OSERR)
  CannotCreate = 73,  // output cannot be created (EX_CANTCREAT)
  IoError = 74,       // I/O error while writing (EX_IOERR)
  Interrupted = 130,  // stopped by a signal (the CLI exits 128 + the signal number)
};

inline int exitCode(ErrorKind kind) {
  return static_cast<int>(kind);
}

class Error : public std::runtime_error {
 public:
  // |where| is the place: "file:line:col", "file: /json/pointer" or just a file name.
  Error(ErrorKind kind, std::string where, const std::string& message)
      : std::runtime_error(where.empty() ? message : where + ": " + message),
        kind_(kind),
        where_(std::move(where)) {}

  ErrorKind kind() const { return kind_; }
  const std::string& where() const { return where_; }

 private:
  ErrorKind kind_;
  std::string where_;
};

[[noreturn]] inline void fail(ErrorKind kind, std::string where, const std::string& message) {
  throw Error(kind, std::move(where), message);
}

}  // namespace fcd
