#include "io/byte_sink.h"

#include <algorithm>
#include <cstring>

#include "core/memory_pages.h"

namespace fcd {

namespace {

// A chunk buffer mapped in one call rather than a page fault per 4 KB (a fresh frame's sink
// is part of the time before the first frame).
void sizeChunk(std::string& s, std::size_t n) {
  s.reserve(n);
  populateForWriting(s.data(), n);
  s.resize(n);
}

}  // namespace

ByteSink::ByteSink(Drain drain, std::size_t chunk, DrainOn on)
    : drain_(std::move(drain)), chunk_(chunk), buffer_(&own_) {
  sizeChunk(own_, chunk_);
  // (A buffer too small to leave the string's own storage could not be swapped under the
  // helper's feet.)
  if (on == DrainOn::kHelper && drain_ && chunk_ >= 4096) {
    sizeChunk(spare_, chunk_);
    helper_ = std::thread([this] { helperLoop(); });
  }
}

ByteSink::ByteSink(std::string& out) : buffer_(&out), base_(out.size()), used_(out.size()) {}

ByteSink::~ByteSink() {
  if (!helper_.joinable()) return;
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  helper_.join();
}

void ByteSink::helperLoop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    cv_.wait(lock, [this] { return busy_ || stop_; });
    if (!busy_) return;  // stopped, nothing left
    const std::string_view piece = pending_;
    lock.unlock();
    std::exception_ptr error;
    try {
      drain_(piece);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error && !error_) error_ = error;
    busy_ = false;
    cv_.notify_all();
  }
}

void ByteSink::waitForHelper() {
  if (!helper_.joinable()) return;
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [this] { return !busy_; });
  if (error_) std::rethrow_exception(error_);
}

void ByteSink::handOn(std::string_view piece) {
  if (!helper_.joinable()) {
    drain_(piece);
  } else {
    waitForHelper();
    {
      const std::lock_guard lock(mutex_);
      pending_ = piece;
      busy_ = true;
    }
    cv_.notify_all();
  }
  drained_ += piece.size();
}

void ByteSink::handOnBuffer() {
  if (used_ == 0) return;
  handOn(std::string_view(own_.data(), used_));
  used_ = 0;
  // The helper drains own_ now; the next bytes go to the other buffer.
  if (helper_.joinable()) std::swap(own_, spare_);
}

void ByteSink::makeRoom(std::size_t n) {
  if (drain_) {
    handOnBuffer();
    if (own_.size() < n) {
      waitForHelper();  // the helper may still read the buffer being grown
      own_.resize(n);
    }
    return;
  }
  // Grows geometrically; the tail is cut back to the bytes written in flush().
  buffer_->resize(std::max(buffer_->size() * 3 / 2, used_ + std::max(n, chunk_)));
}

void ByteSink::append(std::string_view bytes) {
  // Whole chunks that already sit in memory (an OBJ frame's face text, tens of MB) go to the
  // drain where they are: copying them into the buffer first would cost a pass over them.
  if (drain_ && chunk_ > 0 && bytes.size() >= chunk_) {
    handOnBuffer();
    while (bytes.size() >= chunk_) {
      handOn(bytes.substr(0, chunk_));
      bytes.remove_prefix(chunk_);
    }
    waitForHelper();  // the caller's bytes need not outlive the call
  }
  while (!bytes.empty()) {
    if (buffer_->size() == used_) makeRoom(1);
    const std::size_t n = std::min(bytes.size(), buffer_->size() - used_);
    std::memcpy(buffer_->data() + used_, bytes.data(), n);
    used_ += n;
    bytes.remove_prefix(n);
  }
}

void ByteSink::flush() {
  if (!drain_) {
    buffer_->resize(used_);
    return;
  }
  handOnBuffer();
  waitForHelper();
}

}  // namespace fcd
