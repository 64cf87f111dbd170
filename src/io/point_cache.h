// What PC2 and MDD share: a header fixed by the whole sequence, then float32 x, y, z per
// point per frame, each frame at its own offset (see formats/pc2/pc2.h, formats/mdd/mdd.h).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/format.h"

namespace fcd {

// |header| gives the bytes before the first frame for a sequence of frames of |points|
// points; |big_endian| is the byte order of every number in the file.
using PointCacheHeader = std::function<std::string(std::size_t points, const SequenceInfo& info)>;
std::unique_ptr<FixedFrameEncoder> makePointCacheEncoder(const Mesh& rest, PointCacheHeader header,
                                                         bool big_endian);

// The |frames| x |points| float32 positions from |at| on in |bytes|, which the caller has
// checked are there.
std::vector<std::vector<Vec3>> readPointCacheFrames(const std::string& bytes, std::size_t at,
                                                    std::size_t frames, std::size_t points,
                                                    bool big_endian);

// A DataInvalid error naming |label| unless |bytes| holds exactly |need| bytes.
void requirePointCacheSize(const std::string& bytes, std::uint64_t need, const std::string& label);

// What a point cache carries: it plays on the rest mesh loaded beside it, which keeps
// everything but the positions; only the deformed normals are lost (the host recomputes them).
FormatCarries pointCacheCarries();

}  // namespace fcd
