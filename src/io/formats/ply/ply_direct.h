// A binary PLY body read straight into a Mesh, in one pass and one allocation per array.
//
// It makes what the guard and OpenMesh 9.0's reader make of the same file, value for value:
// coordinates, normals and texture coordinates (u or s, v or t) rounded to float32, a missing
// component 0; colours as OpenMesh's 8-bit colours (an integer's low byte, a float32 times 255
// truncated) times float32(1/255); faces in file order, each from its first corner. It gives up
// (returns nothing) wherever the old path would do something else: anything the guard refuses
// or warns of (so that the guard, run next, gives the same message), a face OpenMesh would drop
// or split (see ply_fans.h), a float colour out of int range, a vertex element with lists.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/formats/ply/ply_header.h"
#include "mesh/mesh.h"

namespace fcd {

// |h| and |input| must have passed checkElements and checkBodySize; |h| is binary. Throws only
// what the guard would throw first (an element count past the file's size or the limit).
// Appends to |warnings| what the guard would warn of.
std::optional<Mesh> readBinaryPlyDirect(std::string_view bytes, const PlyHeader& h,
                                        const OpenMeshInput& input, const std::string& label,
                                        std::vector<std::string>& warnings);

// The guard's warning for |extra| bytes after the last element, at byte |offset|.
std::string trailingBytesWarning(const std::string& label, std::size_t offset, std::size_t extra);

}  // namespace fcd
