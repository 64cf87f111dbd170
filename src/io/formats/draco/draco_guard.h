// The guard a .drc file passes before Draco 1.5.5's decoder sees it.
//
// The decoder sizes its tables from counts in the connectivity header before it reads any
// connectivity: a damaged 200-byte file claiming 400 million faces made it allocate 1.5 GB
// (CornerTable::Reset, vector::reserve) before failing. guardDracoFile parses the header
// (magic, version, geometry type, method, flags, metadata, traversal type) and the counts as
// that decoder reads them, and refuses counts that cannot be right: more faces or vertices per
// byte of the data that follows them than the limits below, counts Draco itself would refuse
// once it had decoded them (an edgebreaker mesh has at most two faces per symbol), and what
// the memory budget cannot hold.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace fcd {

// Draco's entropy coding can decode a few bytes into a large mesh, so a count cannot be proved
// wrong by the file's size; these are limits instead, per byte of the data after the counts.
// Measured: fcdeform's writer makes 0.05 to 0.4 vertices a byte (any --draco-bits); Draco's
// encoder on a flat 700 x 700 grid makes 27 faces and 13 vertices a byte at its default 11-bit
// quantisation, 65 and 33 at 4 bits, 470 and 240 at 1 bit (refused). Each vertex may carry
// attributes of up to 255 components, which Draco allocates before it reads them.
inline constexpr std::uint64_t kMaxDracoFacesPerByte = 128;
inline constexpr std::uint64_t kMaxDracoVerticesPerByte = 64;
// The attribute values the decoder allocates (vertices x components x (value size + 4)) may
// take this many bytes per byte of the file, or kMinDracoAttributeBytes, whichever is more (and
// never more than the memory budget): checked once Draco has read the attribute descriptors,
// before it allocates the values. The positions of the grid above take about 310 a byte.
inline constexpr std::uint64_t kMaxDracoAttributeBytesPerByte = 4096;
inline constexpr std::uint64_t kMinDracoAttributeBytes = std::uint64_t{64} << 20;

struct DracoCounts {
  int version_major = 0, version_minor = 0;
  int method = 0;              // 0 sequential, 1 edgebreaker
  std::uint64_t faces = 0;     // as the connectivity header declares them
  std::uint64_t vertices = 0;  // points (sequential) or encoded vertices (edgebreaker)
};

// Throws fcd::Error (DataInvalid) naming |label| and the byte offset of the field at fault.
DracoCounts guardDracoFile(std::string_view bytes, const std::string& label);

}  // namespace fcd
