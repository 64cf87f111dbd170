// What the CLI tells the user while it works: plain lines, one JSON object per line
// (--log-json, for farm log collectors), or a progress bar when stderr is a terminal.
#pragma once

#include <ostream>
#include <string>

namespace fcd::cli {

enum class LogMode { Quiet, Normal, Verbose, Json };

class Log {
 public:
  Log(std::ostream& err, LogMode mode, bool progress_bar)
      : err_(err), mode_(mode), bar_(progress_bar && mode == LogMode::Normal) {}

  LogMode mode() const { return mode_; }
  void warning(const std::string& message);
  void error(const std::string& message, int exit_code);
  // The line error() prints, without its newline.
  std::string errorLine(const std::string& message, int exit_code) const;
  // A frame finished (or was skipped by --resume); |done| of |total| so far.
  void frame(double frame, const std::string& path, std::size_t bytes, double seconds, bool skipped,
             std::size_t done, std::size_t total);
  void finished(std::size_t frames, std::size_t skipped, double seconds);
  // In Json mode, prints |object| (one JSON object, {"event":...}) as a line; else nothing.
  void event(const std::string& object);

 private:
  void clearBar();
  std::ostream& err_;
  LogMode mode_;
  bool bar_;
  bool bar_shown_ = false;
};

// JSON string literal for |s|.
std::string jsonQuote(const std::string& s);

}  // namespace fcd::cli
