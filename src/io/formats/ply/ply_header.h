// The PLY header as the guard and the direct reader see it: the lines, the elements and their
// properties, and what OpenMesh 9.0 would make of each property fcdeform keeps.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "io/openmesh_reader.h"

namespace fcd {

struct ScalarType {
  std::size_t size = 0;  // 0: not a PLY type
  bool is_float = false, is_signed = false;
};

// How OpenMesh 9.0 reads a property fcdeform keeps.
enum class Role {
  kFloat,    // vertex x y z nx ny nz u v s t: read as float, so the type must be float or double
  kColor,    // vertex red green blue alpha diffuse_*: float if the type is float32, else an int
  kIndices,  // the face's vertex_indices list
  kDropped,  // not given to OpenMesh
};

struct PlyProperty {
  std::string name, type_name;
  ScalarType type;  // a scalar's type, a list's entry type
  bool list = false;
  ScalarType count_type;  // a list's count type
  Role role = Role::kDropped;
  bool color_as_float = false;
  int line = 0;
};

struct PlyElement {
  std::string name;
  std::uint32_t count = 0;
  int line = 0;
  std::vector<PlyProperty> properties;

  bool hasLists() const {
    for (const PlyProperty& q : properties)
      if (q.list) return true;
    return false;
  }
  // A binary record's bytes when every list is empty: the least a record can take.
  std::uint64_t fixedBytes() const {
    std::uint64_t n = 0;
    for (const PlyProperty& q : properties) n += q.list ? q.count_type.size : q.type.size;
    return n;
  }
};

struct PlyHeader {
  std::string format;
  std::vector<PlyElement> elements;
  std::size_t body = 0;  // the first byte after the end_header line
  int body_line = 0;     // the line of end_header
};

// Throws fcd::Error (DataInvalid) naming |label| and the line.
PlyHeader parseHeader(std::string_view bytes, const std::string& label);

// Which properties OpenMesh will get (their roles), and the rules for reading them right; fills
// |input|'s counts. Throws fcd::Error (DataInvalid) naming |label| and the line.
void checkElements(PlyHeader& h, const std::string& label, OpenMeshInput& input);

// Throws fcd::Error (DataInvalid) when the bytes after the header cannot hold the smallest body
// the header allows: each element its binary size (lists empty), or two characters per ASCII
// word.
void checkBodySize(std::string_view bytes, const PlyHeader& h, const OpenMeshInput& input,
                   const std::string& label);

// An integer of type |t| at |p|, sign-extended when the type is signed.
inline std::int64_t readInteger(const char* p, const ScalarType& t, bool big_endian) {
  std::uint64_t u = 0;
  for (std::size_t i = 0; i < t.size; ++i) {
    const std::size_t byte = big_endian ? i : t.size - 1 - i;
    u = (u << 8) | static_cast<unsigned char>(p[byte]);
  }
  if (t.is_signed && t.size < 8 && (u >> (8 * t.size - 1)))
    return static_cast<std::int64_t>(u) - (std::int64_t{1} << (8 * t.size));
  return static_cast<std::int64_t>(u);
}

}  // namespace fcd
