// The one encoder behind PC2 and MDD: a header fixed by the whole sequence, then float32
// x, y, z per point per frame, each frame at its own offset (see point_cache_format.h).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "io/format.h"

namespace fcd {

// |header| gives the bytes before the first frame for |rest| and the sequence; |big_endian|
// is the byte order of every number in the file.
using PointCacheHeader = std::function<std::string(const Mesh& rest, const SequenceInfo& info)>;
std::unique_ptr<FixedFrameEncoder> makePointCacheEncoder(PointCacheHeader header, bool big_endian);

// What a point cache carries: it plays on the rest mesh loaded beside it, which keeps
// everything but the positions; only the deformed normals are lost (the host recomputes them).
FormatCarries pointCacheCarries();

}  // namespace fcd
