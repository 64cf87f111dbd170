// The manifests' checksum is XXH64 as `xxhsum -H1` prints it, whether the bytes are in memory or
// are a mapped file's (summed from copies of its pieces). The expected values are xxhsum's.
#include "core/checksum.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "core/file_read.h"

namespace fcd {
namespace {

std::string generated(std::size_t n) {
  std::string s(n, '\0');
  for (std::uint64_t i = 0; i < n; ++i) s[i] = static_cast<char>(((i * 2654435761u) >> 13) & 0xff);
  return s;
}

TEST(Checksum, IsXxhsumsInMemoryAndFromAMappedFile) {
  const std::string all = generated(5000003);
  // printf ... | xxhsum -H1 of the same bytes.
  const struct {
    std::size_t at, n;
    const char* expected;
  } cases[] = {{0, 3, "28823e205e353f69"},
               {0, 1 << 20, "ae5ba942a34abdcf"},
               {0, (1 << 20) + 1, "41a52243e41dd1cd"},
               {0, all.size(), "4b6534f2c52df312"},
               {7, 3000000, "b7ef1910f7e8dd36"}};
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("fcd_checksum_" + std::to_string(::getpid()) + ".bin"))
                               .string();
  for (const auto& c : cases) {
    const std::string_view bytes = std::string_view(all).substr(c.at, c.n);
    EXPECT_EQ(checksumHex(bytes), c.expected) << c.n;
    {
      std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
      const MappedFile file(path, 1 << 24);
      EXPECT_EQ(checksumHex(file), c.expected) << c.n;
    }
    {
      Checksum pieces;
      for (std::size_t k = 0; k < c.n; k += 777777)
        pieces.update(
            std::string_view(all).substr(c.at + k, std::min<std::size_t>(777777, c.n - k)));
      EXPECT_EQ(pieces.hex(), c.expected) << c.n;
    }
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace fcd
