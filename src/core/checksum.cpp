#include "core/checksum.h"

#include <cstdio>

#include "core/file_read.h"

#define XXH_INLINE_ALL
#include <xxhash.h>

namespace fcd {

namespace {

std::string hex(unsigned long long h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", h);
  return buf;
}

}  // namespace

std::string checksumHex(std::string_view data) {
  return hex(XXH64(data.data(), data.size(), 0));
}

struct Checksum::State {
  XXH64_state_t xxh;
};

Checksum::Checksum() : state_(std::make_unique<State>()) {
  XXH64_reset(&state_->xxh, 0);
}

Checksum::~Checksum() = default;

void Checksum::update(std::string_view bytes) {
  XXH64_update(&state_->xxh, bytes.data(), bytes.size());
}

std::string Checksum::hex() const {
  return fcd::hex(XXH64_digest(&state_->xxh));
}

std::string checksumHex(const MappedFile& file) {
  // The pieces go through one buffer, whose pages stay mapped.
  constexpr std::size_t kPiece = std::size_t{1} << 20;
  const std::string_view data = file.bytes();
  std::string buffer(kPiece, '\0');
  Checksum sum;
  for (std::size_t at = 0; at < data.size(); at += kPiece) {
    const std::string_view piece = data.substr(at, kPiece);
    sum.update(file.copy(piece, buffer.data()) ? std::string_view(buffer.data(), piece.size())
                                               : piece);
  }
  return sum.hex();
}

}  // namespace fcd
