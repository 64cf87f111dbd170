// Where an encoder puts a file's bytes. A sink with a drain keeps a small buffer and hands it
// on (to a file, a checksum) each time it fills, so that a frame never sits whole in memory and
// its bytes are written and summed while they are still in the cache (`dd` on the development
// machine wrote 1 MB blocks up to four times as fast as 210 MB ones). A sink without a drain
// collects everything into a string (tests, standard output).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace fcd {

class ByteSink {
 public:
  using Drain = std::function<void(std::string_view)>;
  static constexpr std::size_t kChunk = std::size_t{1} << 20;

  // Hands the bytes to |drain| in pieces of about |chunk| bytes.
  explicit ByteSink(Drain drain, std::size_t chunk = kChunk);
  // Collects the bytes into |out| (appended), which must outlive the sink.
  explicit ByteSink(std::string& out);
  ByteSink(const ByteSink&) = delete;
  ByteSink& operator=(const ByteSink&) = delete;

  // Room for at least |n| bytes at the returned pointer; commit() says where they ended.
  char* reserve(std::size_t n) {
    if (buffer_->size() - used_ < n) makeRoom(n);
    return buffer_->data() + used_;
  }
  void commit(const char* end) { used_ = static_cast<std::size_t>(end - buffer_->data()); }

  void append(std::string_view bytes);
  // Hands on what is buffered (a collecting sink trims its string to what was written).
  void flush();
  // Bytes appended so far.
  std::uint64_t size() const { return drained_ + used_ - base_; }

 private:
  void makeRoom(std::size_t n);

  Drain drain_;
  std::size_t chunk_ = kChunk;
  std::string own_;
  std::string* buffer_;   // own_, or the string collected into
  std::size_t base_ = 0;  // where this sink's bytes begin in *buffer_
  std::size_t used_ = 0;  // end of the bytes written into *buffer_
  std::uint64_t drained_ = 0;
};

}  // namespace fcd
