#include "log.h"

#include <cstdio>

#include "core/frame_number.h"

namespace fcd::cli {

std::string jsonQuote(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

void Log::clearBar() {
  if (bar_shown_) {
    err_ << "\r\033[K";
    bar_shown_ = false;
  }
}

void Log::warning(const std::string& message) {
  if (mode_ == LogMode::Quiet) return;
  clearBar();
  if (mode_ == LogMode::Json)
    err_ << "{\"event\":\"warning\",\"message\":" << jsonQuote(message) << "}\n";
  else
    err_ << "fcdeform: warning: " << message << "\n";
}

std::string Log::errorLine(const std::string& message, int exit_code) const {
  if (mode_ == LogMode::Json)
    return "{\"event\":\"error\",\"exit_code\":" + std::to_string(exit_code) +
           ",\"message\":" + jsonQuote(message) + "}";
  return "fcdeform: error: " + message;
}

void Log::error(const std::string& message, int exit_code) {
  clearBar();
  err_ << errorLine(message, exit_code) << "\n";
}

void Log::frame(double frame, const std::string& path, std::size_t bytes, double seconds,
                bool skipped, std::size_t done, std::size_t total) {
  if (mode_ == LogMode::Json) {
    char secs[32];
    std::snprintf(secs, sizeof secs, "%.6f", seconds);
    err_ << "{\"event\":\"" << (skipped ? "frame_skipped" : "frame_written")
         << "\",\"frame\":" << frameText(frame) << ",\"file\":" << jsonQuote(path)
         << ",\"bytes\":" << bytes << ",\"seconds\":" << secs << "}\n";
  } else if (mode_ == LogMode::Verbose) {
    err_ << "fcdeform: frame " << frameText(frame)
         << (skipped ? " complete already: " : " written: ") << path << " (" << bytes << " bytes, "
         << seconds << " s)\n";
  } else if (bar_) {
    const int width = 30;
    const int filled = total ? static_cast<int>(width * done / total) : width;
    err_ << "\r[" << std::string(static_cast<size_t>(filled), '#')
         << std::string(static_cast<size_t>(width - filled), ' ') << "] " << done << "/" << total
         << " frames" << std::flush;
    bar_shown_ = true;
  }
}

void Log::finished(std::size_t frames, std::size_t skipped, double seconds) {
  clearBar();
  if (mode_ == LogMode::Json) {
    char secs[32];
    std::snprintf(secs, sizeof secs, "%.6f", seconds);
    err_ << "{\"event\":\"done\",\"frames\":" << frames << ",\"skipped\":" << skipped
         << ",\"seconds\":" << secs << "}\n";
  }
}

void Log::event(const std::string& object) {
  if (mode_ != LogMode::Json) return;
  clearBar();
  err_ << object << "\n";
}

}  // namespace fcd::cli
