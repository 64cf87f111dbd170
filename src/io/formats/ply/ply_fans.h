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
#include <memory>
#include <vector>

namespace fcd {

// The corners of a mesh seen from their vertices (each with its previous and next corner's
// vertex), grouped by vertex with a counting sort in parts side by side: each part counts the
// corners of its faces in a table of its own, place() turns the counts into places, and each
// part adds its wedges. Parts of consecutive faces, in order, keep every vertex's wedges in
// face order whatever the number of parts; the answer does not depend on it anyway.
class WedgeTable {
 public:
  WedgeTable(std::size_t vertices, std::size_t parts);

  // Part |part|'s counts, one a vertex, zero: the caller adds 1 for every corner of the part.
  std::uint32_t* counts(std::size_t part) { return counts_.get() + part * vertices_; }
  // Room for |wedges| wedges (the corners to come, where the caller knows them), mapped while
  // the counts are made; may run beside them, on another thread. place() makes the room where
  // it is missing or of another size.
  void reserve(std::size_t wedges);
  // After every part's counts: where each part's wedges go.
  void place();
  // A corner of vertex |v| after a corner of |a| and before one of |b|, added by the part that
  // counted it, in face order.
  void add(std::size_t part, std::uint32_t v, std::uint32_t a, std::uint32_t b) {
    wedges_[counts_[part * vertices_ + v]++] = {a, b};
  }
  // After every part's wedges: whether the faces around every vertex form one fan.
  bool fans();

  struct Wedge {
    std::uint32_t a, b;
  };

 private:
  std::size_t vertices_, parts_;
  struct Free {
    void operator()(void* p) const;
  };
  std::unique_ptr<std::uint32_t[], Free> counts_;  // parts_ tables, then the places they become
  std::unique_ptr<std::uint32_t[]> start_;         // vertex v's wedges: [start_[v], start_[v + 1])
  std::unique_ptr<Wedge[]> wedges_;
  std::size_t room_ = 0;  // wedges_'s size, but for the slack
};

// |offsets| as in Mesh, |corners| the corners' vertex indices (Corner::v, 4 bytes a corner
// rather than 12: the check reads them three times), each below |vertices|. True when no face
// repeats a corner, has fewer than 3 corners, or breaks the condition above.
bool facesJoinAsGiven(const std::vector<std::uint32_t>& offsets,
                      const std::vector<std::uint32_t>& corners, std::size_t vertices);

}  // namespace fcd
