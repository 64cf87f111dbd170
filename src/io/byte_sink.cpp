#include "io/byte_sink.h"

#include <algorithm>
#include <cstring>

#include "core/memory_pages.h"

namespace fcd {

ByteSink::ByteSink(Drain drain, std::size_t chunk)
    : drain_(std::move(drain)), chunk_(chunk), buffer_(&own_) {
  // Mapped in one call rather than a page fault per 4 KB (a fresh frame's sink is part of the
  // time before the first frame).
  own_.reserve(chunk_);
  populateForWriting(own_.data(), chunk_);
  own_.resize(chunk_);
}

ByteSink::ByteSink(std::string& out) : buffer_(&out), base_(out.size()), used_(out.size()) {}

void ByteSink::makeRoom(std::size_t n) {
  if (drain_) {
    flush();
    if (own_.size() < n) own_.resize(n);
    return;
  }
  // Grows geometrically; the tail is cut back to the bytes written in flush().
  buffer_->resize(std::max(buffer_->size() * 3 / 2, used_ + std::max(n, chunk_)));
}

void ByteSink::append(std::string_view bytes) {
  // Whole chunks that already sit in memory (an OBJ frame's face text, tens of MB) go to the
  // drain where they are: copying them into the buffer first would cost a pass over them.
  if (drain_ && chunk_ > 0 && bytes.size() >= chunk_) {
    flush();
    while (bytes.size() >= chunk_) {
      drain_(bytes.substr(0, chunk_));
      drained_ += chunk_;
      bytes.remove_prefix(chunk_);
    }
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
  if (used_ == 0) return;
  drain_(std::string_view(own_.data(), used_));
  drained_ += used_;
  used_ = 0;
}

}  // namespace fcd
