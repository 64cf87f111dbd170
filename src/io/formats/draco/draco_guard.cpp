#include "io/formats/draco/draco_guard.h"

#include <cstring>
#include <limits>

#include "core/error.h"
#include "io/mesh_limits.h"

namespace fcd {

namespace {

constexpr int version(int major, int minor) {
  return major << 8 | minor;
}

// Reads fields as Draco's DecoderBuffer does (little-endian), failing with the byte offset.
class DracoReader {
 public:
  DracoReader(std::string_view bytes, const std::string& label) : b_(bytes), label_(label) {}

  std::size_t pos() const { return p_; }
  std::size_t left() const { return b_.size() - p_; }
  std::string at(std::size_t offset) const { return label_ + ": byte " + std::to_string(offset); }
  [[noreturn]] void bad(std::size_t offset, const std::string& why) const {
    fail(ErrorKind::DataInvalid, at(offset), why);
  }

  std::uint64_t fixed(std::size_t size, const char* what) {
    if (left() < size) bad(p_, std::string("truncated Draco file: it ends in ") + what);
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < size; ++i)
      v |= std::uint64_t{static_cast<unsigned char>(b_[p_ + i])} << (8 * i);
    p_ += size;
    return v;
  }
  // Draco's varint for a uint32_t: at most 5 bytes, higher bits dropped.
  std::uint32_t varint(const char* what) {
    const std::size_t start = p_;
    std::uint64_t v = 0;
    for (int i = 0;; ++i) {
      if (i == 5) bad(start, std::string("a damaged number (varint) in ") + what);
      const std::uint64_t byte = fixed(1, what);
      v |= (byte & 0x7f) << (7 * i);
      if (!(byte & 0x80)) break;
    }
    return static_cast<std::uint32_t>(v);
  }
  // A count stored as uint32 before bitstream version |varint_from|, as a varint since.
  std::uint32_t count(int bitstream, int varint_from, const char* what) {
    return bitstream < varint_from ? static_cast<std::uint32_t>(fixed(4, what)) : varint(what);
  }
  void skip(std::uint64_t n, const char* what) {
    if (n > left()) bad(p_, std::string("truncated Draco file: it ends in ") + what);
    p_ += static_cast<std::size_t>(n);
  }

 private:
  std::string_view b_;
  const std::string& label_;
  std::size_t p_ = 0;
};

// Geometry metadata (MetadataDecoder): per attribute an id and a metadata block, then the
// file's block. A block is entries (a name of a length byte, then a size and that many bytes)
// and named sub-blocks, which follow it in depth-first order.
void skipMetadata(DracoReader& in) {
  const std::size_t start = in.pos();
  const auto block = [&](std::uint64_t& pending) {
    const std::uint32_t entries = in.varint("the metadata");
    if (entries > in.left()) in.bad(start, "damaged Draco metadata (too many entries)");
    for (std::uint32_t e = 0; e < entries; ++e) {
      in.skip(in.fixed(1, "the metadata"), "the metadata");
      const std::uint32_t size = in.varint("the metadata");
      if (size == 0) in.bad(start, "damaged Draco metadata (an empty entry)");
      in.skip(size, "the metadata");
    }
    const std::uint32_t subs = in.varint("the metadata");
    if (subs > in.left()) in.bad(start, "damaged Draco metadata (too many sub-metadata)");
    pending += subs;
  };
  const auto tree = [&] {
    std::uint64_t pending = 0;
    block(pending);
    for (; pending > 0; --pending) {
      in.skip(in.fixed(1, "the metadata"), "the metadata");  // the sub-block's name
      block(pending);
    }
  };
  const std::uint32_t attributes = in.varint("the metadata");
  if (attributes > in.left()) in.bad(start, "damaged Draco metadata (too many attributes)");
  for (std::uint32_t a = 0; a < attributes; ++a) {
    in.varint("the metadata");  // the attribute's unique id
    tree();
  }
  tree();
}

}  // namespace

DracoCounts guardDracoFile(std::string_view bytes, const std::string& label) {
  if (bytes.size() < 5 || std::memcmp(bytes.data(), "DRACO", 5) != 0)
    fail(ErrorKind::DataInvalid, label, "not a Draco file (it does not start with DRACO)");
  DracoReader in(bytes, label);
  in.skip(5, "the header");
  DracoCounts c;
  c.version_major = static_cast<int>(in.fixed(1, "the header"));
  c.version_minor = static_cast<int>(in.fixed(1, "the header"));
  const std::size_t type_at = in.pos();
  const auto type = in.fixed(1, "the header");
  c.method = static_cast<int>(in.fixed(1, "the header"));
  const auto flags = in.fixed(2, "the header");
  if (type == 0) in.bad(type_at, "the Draco file holds a point cloud, not a mesh");
  if (type != 1) in.bad(type_at, "unknown Draco geometry type " + std::to_string(type));
  const int v = version(c.version_major, c.version_minor);
  if (c.version_major < 1 || v > version(2, 2))
    in.bad(5, "Draco mesh bitstream version " + std::to_string(c.version_major) + "." +
                  std::to_string(c.version_minor) + " (Draco 1.5.5 reads 1.0 to 2.2)");
  if (c.method != 0 && c.method != 1)
    in.bad(type_at + 1, "unknown Draco mesh encoding method " + std::to_string(c.method));
  if (v >= version(1, 3) && (flags & 0x8000)) skipMetadata(in);

  std::size_t counts_at = in.pos();
  const auto tooMany = [&](std::uint64_t n, const char* what, std::uint64_t per_byte) {
    in.bad(counts_at, "the Draco header claims " + std::to_string(n) + " " + what + ", but the " +
                          std::to_string(in.left()) +
                          " bytes after the counts cannot encode that many: fcdeform reads at "
                          "most " +
                          std::to_string(per_byte) + " " + what +
                          " per byte of Draco data (damaged file?)");
  };
  if (c.method == 0) {  // MeshSequentialDecoder::DecodeConnectivity
    c.faces = in.count(v, version(2, 2), "the face count");
    c.vertices = in.count(v, version(2, 2), "the point count");
    // Draco's own bound: each face's three indices take three bytes at the least.
    if (c.faces > in.left() / 3)
      in.bad(counts_at, "the Draco header claims " + std::to_string(c.faces) + " faces, but only " +
                            std::to_string(in.left()) +
                            " bytes follow for their indices (damaged file?)");
    if (c.vertices > kMaxDracoVerticesPerByte * in.left())
      tooMany(c.vertices, "points", kMaxDracoVerticesPerByte);
  } else {  // MeshEdgebreakerDecoder: the traversal type, then the connectivity counts
    const std::size_t traversal_at = in.pos();
    if (in.fixed(1, "the header") > 2)
      in.bad(traversal_at, "unknown Draco edgebreaker traversal type");
    counts_at = in.pos();
    if (v < version(2, 2)) in.count(v, version(2, 0), "the vertex counts");  // new vertices
    c.vertices = in.count(v, version(2, 0), "the vertex count");
    c.faces = in.count(v, version(2, 0), "the face count");
    in.fixed(1, "the attribute count");
    const std::uint64_t symbols = in.count(v, version(2, 0), "the symbol count");
    const std::uint64_t splits = in.count(v, version(2, 0), "the split symbol count");
    if (c.faces > std::numeric_limits<std::int32_t>::max() / 3 || c.faces < symbols)
      in.bad(counts_at, "the Draco header claims " + std::to_string(c.faces) + " faces for " +
                            std::to_string(symbols) + " symbols (damaged file?)");
    // Each symbol adds a face, and each component at most one more face at its start.
    if (c.faces > 2 * symbols)
      in.bad(counts_at, "the Draco header claims " + std::to_string(c.faces) + " faces, but its " +
                            std::to_string(symbols) + " symbols make at most " +
                            std::to_string(2 * symbols) + " (damaged file?)");
    if (c.faces > kMaxDracoFacesPerByte * in.left())
      tooMany(c.faces, "faces", kMaxDracoFacesPerByte);
    if (c.vertices + splits > kMaxDracoVerticesPerByte * in.left())
      tooMany(c.vertices + splits, "vertices", kMaxDracoVerticesPerByte);
  }
  checkElementCount(3 * c.faces, 0, 0, "face corners", in.at(counts_at));
  checkElementCount(c.vertices, 0, 0, "vertices", in.at(counts_at));
  // Draco's tables and the mesh fcdeform builds from them, about 130 bytes a face and 70 a
  // vertex at their peak.
  checkMemory(130 * c.faces + 70 * c.vertices, "decoding the Draco mesh", label);
  return c;
}

}  // namespace fcd
