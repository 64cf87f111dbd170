// The signatures the formats declare: a file's first bytes say which format it is.
#include <gtest/gtest.h>

#include "io/format.h"

#include "io/byte_order.h"
#include "support/golden.h"

namespace fcd::test {
namespace {

// The name of the format whose signature |bytes| carry, or "".
std::string sniffMeshFormat(std::string_view bytes) {
  static const FormatRegistry registry = builtinFormats();
  const FormatDescriptor* f = registry.recognise(bytes);
  return f ? f->name : "";
}

TEST(Signature, MagicWordsNameTheFormat) {
  EXPECT_EQ(sniffMeshFormat("ply\nformat ascii 1.0\n"), "ply");
  EXPECT_EQ(sniffMeshFormat("ply\r\nformat ascii 1.0\r\n"), "ply");
  EXPECT_EQ(sniffMeshFormat("ply\rformat binary_little_endian 1.0\r"), "ply");
  EXPECT_EQ(sniffMeshFormat("OFF\n8 6 0\n"), "off");
  EXPECT_EQ(sniffMeshFormat("STCNOFF\n"), "off");
  EXPECT_EQ(sniffMeshFormat("OFF BINARY\n"), "off");
  EXPECT_EQ(sniffMeshFormat("OFFICE\n"), "");
  EXPECT_EQ(sniffMeshFormat("glTF\x02"), "glb");
  EXPECT_EQ(sniffMeshFormat("DRACO\x02\x02"), "draco");
  EXPECT_EQ(sniffMeshFormat("solid cube\n facet normal 0 0 1\n"), "stl");
  EXPECT_EQ(sniffMeshFormat(readText(testdata("meshes/test_sphere.stl"))), "stl");
  EXPECT_EQ(sniffMeshFormat(readText(testdata("meshes/cube_att.drc"))), "draco");
  EXPECT_EQ(sniffMeshFormat(readText(testdata("meshes/test_pos_color.ply"))), "ply");
}

TEST(Signature, ObjIsATextWhoseFirstStatementIsAnObjKeyword) {
  EXPECT_EQ(sniffMeshFormat("# made by hand\n\nv 0 0 0\n"), "obj");
  EXPECT_EQ(sniffMeshFormat("mtllib cube.mtl\nv 0 0 0\n"), "obj");
  EXPECT_EQ(sniffMeshFormat("\xEF\xBB\xBFv 0 0 0\n"), "obj");
  for (const char* name : {"cube.obj", "spot.obj", "cornell_box.obj", "fuze.obj"})
    EXPECT_EQ(sniffMeshFormat(readText(testdata(std::string("meshes/") + name))), "obj") << name;
  EXPECT_EQ(sniffMeshFormat(""), "");
  EXPECT_EQ(sniffMeshFormat("# only a comment\n"), "");
  EXPECT_EQ(sniffMeshFormat("hello world\n"), "");
  EXPECT_EQ(sniffMeshFormat(std::string("v\0\0\0 1 2", 9)), "");
}

TEST(Signature, BinaryStlIsKnownByItsSize) {
  std::string stl(80, ' ');
  appendU32(stl, 2);
  EXPECT_EQ(sniffMeshFormat(stl + std::string(100, '\0')), "stl");
  EXPECT_EQ(sniffMeshFormat(stl + std::string(99, '\0')), "");
}

}  // namespace
}  // namespace fcd::test
