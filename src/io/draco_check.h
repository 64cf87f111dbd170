// The check a .drc file passes before Draco 1.5.5's decoder sees it.
//
// The decoder sizes its tables from counts in the connectivity header before it reads any
// connectivity: a damaged 200-byte file claiming 400 million faces made it allocate 1.5 GB
// (CornerTable::Reset, vector::reserve) before failing. checkDracoFile parses the header
// (magic, version, geometry type, method, flags, metadata, traversal type) and the counts as
// that decoder reads them, and refuses counts that cannot be right: more faces or vertices
// than kMaxDracoElementsPerByte per byte of the data that follows them, or counts Draco itself
// would refuse once it had decoded them (an edgebreaker mesh has at most two faces per
// symbol), and what the memory budget cannot hold.
#pragma once

#include <cstdint>
#include <string>

namespace fcd {

// Draco's entropy coding gets real meshes to a few faces per byte (1 to 30 at its default
// quantisation); only degenerate input such as a flat grid quantised to a few bits goes past
// a few hundred. A count beyond this many per remaining byte is taken as damage.
inline constexpr std::uint64_t kMaxDracoElementsPerByte = 1024;

struct DracoCounts {
  int version_major = 0, version_minor = 0;
  int method = 0;              // 0 sequential, 1 edgebreaker
  std::uint64_t faces = 0;     // as the connectivity header declares them
  std::uint64_t vertices = 0;  // points (sequential) or encoded vertices (edgebreaker)
};

// Throws fcd::Error (DataInvalid) naming |label| and the byte offset of the field at fault.
DracoCounts checkDracoFile(const std::string& bytes, const std::string& label);

}  // namespace fcd
