// Whether OpenMesh 9.0's importer would add every face of a mesh as it is given.
//
// The importer builds a half-edge mesh face by face. A face it cannot add (a corner repeated, a
// directed edge already used, a vertex already closed all round, a patch it cannot re-link) is
// either dropped or given copies of its vertices, which the PLY reader then points back at the
// file's first vertex of the same position. None of that can happen when every directed edge
// belongs to one face and the faces around every vertex form one fan (a single chain, open or
// closed): then each face joins the pieces already present around each of its corners, and a
// piece never has to be moved, whatever the order of the faces. This check is that sufficient
// condition; a mesh that fails it is read the slow way, through OpenMesh itself.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fcd {

// |offsets| as in Mesh, |corners| the corners' vertex indices (Corner::v, 4 bytes a corner
// rather than 12: the check reads them four times), each below |vertices|. True when no face
// repeats a corner, has fewer than 3 corners, or breaks the condition above.
bool facesJoinAsGiven(const std::vector<std::uint32_t>& offsets,
                      const std::vector<std::uint32_t>& corners, std::size_t vertices);

}  // namespace fcd
