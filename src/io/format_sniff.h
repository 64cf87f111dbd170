// What a mesh file's first bytes say it is, whatever its name: a file named for one format
// and holding another gets a message saying which it looks like, instead of whatever the named
// format's reader makes of it.
#pragma once

#include <string>
#include <string_view>

namespace fcd {

// The registry name ("ply", "off", "stl", "draco", "glb", "obj") of the format whose signature
// |bytes| carry, or "" when none is clear. PLY, OFF, glTF binary, Draco and ASCII STL have a
// magic word at the start; binary STL has a size of 84 + 50 bytes a triangle; OBJ has no
// signature, so a text whose first statement is an OBJ keyword counts as OBJ.
std::string sniffMeshFormat(std::string_view bytes);

}  // namespace fcd
