// Checks a reader makes before it allocates for a mesh, so that a count in a header, a huge
// file or a file that claims more than it holds gets a clear error (DataInvalid, exit 65)
// instead of an out-of-memory abort, swapping, or a loop over garbage.
#pragma once

#include <cstdint>
#include <string>

namespace fcd {

// Vertices, faces and corners are indexed by 32-bit signed integers.
inline constexpr std::uint64_t kMaxMeshElements = 0x7fffffff;

// The memory a run may plan to use: the machine's physical memory (sysconf), lowered by the
// process's address-space limit when one is set.
std::uint64_t memoryBudgetBytes();

// The largest mesh file read (it is held in memory while a reader builds the mesh from it): an
// eighth of the memory budget. Standard input is held to it too.
std::uint64_t meshFileLimitBytes();

// Throws fcd::Error (DataInvalid) naming |label| when |count| elements of |what| could not fit
// in a file of |file_bytes| at |min_bytes_each| bytes apiece, or exceed kMaxMeshElements.
void checkElementCount(std::uint64_t count, std::uint64_t min_bytes_each, std::uint64_t file_bytes,
                       const std::string& what, const std::string& label);

// Throws fcd::Error (DataInvalid) naming |label| when |bytes| (what reading |what| is expected
// to need) exceeds memoryBudgetBytes().
void checkMemory(std::uint64_t bytes, const std::string& what, const std::string& label);

}  // namespace fcd
