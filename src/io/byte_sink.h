// Where an encoder puts a file's bytes. A sink with a drain keeps a small buffer and hands it
// on (to a file, a checksum) each time it fills, so that a frame never sits whole in memory and
// its bytes are written and summed while they are still in the cache (`dd` on the development
// machine wrote 1 MB blocks up to four times as fast as 210 MB ones). A sink without a drain
// collects everything into a string (tests, standard output).
//
// A sink may drain on a helper thread of its own (a frame encoded while the other cores have
// nothing to do: the lone frame of a run): it fills one buffer while the helper drains the
// other, and the drain sees the same pieces in the same order.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

namespace fcd {

class ByteSink {
 public:
  using Drain = std::function<void(std::string_view)>;
  static constexpr std::size_t kChunk = std::size_t{1} << 20;
  enum class DrainOn { kCaller, kHelper };

  // Hands the bytes to |drain| in pieces of about |chunk| bytes (on a helper thread: |on|).
  explicit ByteSink(Drain drain, std::size_t chunk = kChunk, DrainOn on = DrainOn::kCaller);
  // Collects the bytes into |out| (appended), which must outlive the sink.
  explicit ByteSink(std::string& out);
  ~ByteSink();
  ByteSink(const ByteSink&) = delete;
  ByteSink& operator=(const ByteSink&) = delete;

  // Room for at least |n| bytes at the returned pointer; commit() says where they ended.
  char* reserve(std::size_t n) {
    if (buffer_->size() - used_ < n) makeRoom(n);
    return buffer_->data() + used_;
  }
  void commit(const char* end) { used_ = static_cast<std::size_t>(end - buffer_->data()); }

  // The bytes are drained (or copied) before it returns: they need not outlive the call.
  void append(std::string_view bytes);
  // Hands on what is buffered and returns once the drain has it all (a collecting sink trims
  // its string to what was written). Rethrows what the drain threw.
  void flush();
  // Bytes appended so far.
  std::uint64_t size() const { return drained_ + used_ - base_; }

 private:
  void makeRoom(std::size_t n);
  // Hands |piece| to the drain; on the helper, once it is done with the piece before.
  void handOn(std::string_view piece);
  // Hands on the buffer; with a helper, continues in the other buffer meanwhile.
  void handOnBuffer();
  // Returns once the helper has drained everything handed to it; rethrows its error.
  void waitForHelper();
  void helperLoop();

  Drain drain_;
  std::size_t chunk_ = kChunk;
  std::string own_, spare_;
  std::string* buffer_;   // own_, or the string collected into
  std::size_t base_ = 0;  // where this sink's bytes begin in *buffer_
  std::size_t used_ = 0;  // end of the bytes written into *buffer_
  std::uint64_t drained_ = 0;

  // The helper's state: the piece it is to drain (busy_), and what the drain threw.
  std::mutex mutex_;
  std::condition_variable cv_;
  std::string_view pending_;
  bool busy_ = false, stop_ = false;
  std::exception_ptr error_;
  std::thread helper_;  // last: started once the rest is constructed
};

}  // namespace fcd
