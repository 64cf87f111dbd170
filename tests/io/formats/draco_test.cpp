#include "io/formats/draco/draco.h"
#include "io/formats/draco/draco_guard.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "core/error.h"
#include "core/geometry.h"
#include "io/format_test_util.h"
#include "io/mesh_encoding.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
#include <draco/metadata/geometry_metadata.h>

namespace fcd::test {
namespace {

// Half a quantisation step (Draco quantises over the largest extent of the bounding box), plus
// the float32 arithmetic of Draco's quantiser: a few float steps at the largest coordinate.
double halfStep(const std::vector<Vec3>& positions, int bits) {
  const Box b = boundingBox(positions);
  const double extent = std::max({b.max.x - b.min.x, b.max.y - b.min.y, b.max.z - b.min.z});
  double largest = 0;
  for (const Vec3& p : positions)
    largest = std::max({largest, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  return 0.5 * extent / ((1 << bits) - 1) + std::ldexp(largest, -21);
}

// Decodes with the Draco library directly (not fcdeform's reader): positions per point.
std::vector<Vec3> dracoLibraryPositions(const std::string& bytes, size_t* faces) {
  draco::DecoderBuffer buffer;
  buffer.Init(bytes.data(), bytes.size());
  draco::Decoder decoder;
  auto mesh = decoder.DecodeMeshFromBuffer(&buffer);
  EXPECT_TRUE(mesh.ok()) << mesh.status().error_msg_string();
  if (!mesh.ok()) return {};
  const draco::PointAttribute* att =
      mesh.value()->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  std::vector<Vec3> out;
  for (draco::PointIndex p(0); p < mesh.value()->num_points(); ++p) {
    float v[3];
    att->GetMappedValue(p, v);
    out.push_back({v[0], v[1], v[2]});
  }
  *faces = mesh.value()->num_faces();
  return out;
}

void expectWithin(const std::vector<Vec3>& got, const std::vector<Vec3>& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(got[i][k], want[i][k], tol) << "vertex " << i;
}

TEST(DracoFormat, DracoDecodesPositionsInOrderWithinHalfAStep) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const std::vector<Vec3> moved = movedPositions(mesh);
  for (int bits : {8, 14, 20}) {
    FormatOptions o;
    o.set("draco-bits", bits);
    size_t faces = 0;
    const std::vector<Vec3> got =
        dracoLibraryPositions(encodeFrame("draco", o, mesh, {1, 0, moved, {}}), &faces);
    expectWithin(got, moved, halfStep(moved, bits));
    EXPECT_EQ(faces, fanTriangles(mesh).size() / 3);
  }
}

TEST(DracoFormat, FewerBitsMakeASmallerFileAndZeroBitsIsExactFloat) {
  const Mesh mesh = loadTestMesh("spot.obj");
  const std::vector<Vec3> moved = movedPositions(mesh);
  FormatOptions coarse, lossless;
  coarse.set("draco-bits", 8);
  lossless.set("draco-bits", 0);
  const std::string small = encodeFrame("draco", coarse, mesh, {1, 0, moved, {}});
  const std::string exact = encodeFrame("draco", lossless, mesh, {1, 0, moved, {}});
  EXPECT_LT(small.size(), encodeFrame("draco", {}, mesh, {1, 0, moved, {}}).size());
  size_t faces = 0;
  const std::vector<Vec3> got = dracoLibraryPositions(exact, &faces);
  ASSERT_EQ(got.size(), moved.size());
  for (size_t i = 0; i < moved.size(); ++i)
    EXPECT_EQ(got[i].y, static_cast<double>(static_cast<float>(moved[i].y)));
}

TEST(DracoFormat, QuadsAreSplitAndNormalsCarried) {
  const Mesh mesh = loadTestMesh("test_sphere.obj");
  const std::vector<Vec3> moved = movedPositions(mesh), normals = movedNormals(mesh);
  const std::string bytes = encodeFrame("draco", {}, mesh, {1, 0, moved, normals});
  Diagnostics diag;
  const Mesh back = builtinFormats().byName("draco")->read(bytes, "f.drc", diag);
  expectWithin(back.positions, moved, halfStep(moved, 14));
  ASSERT_EQ(back.normals.size(), mesh.positions.size());
  for (size_t s = 0; s < normals.size(); ++s) {
    const Vec3& n = back.normals[static_cast<size_t>(mesh.normal_vertex[s])];
    EXPECT_GT(dot(n, normals[s]), 0.999) << s;  // 10-bit octahedral normals
  }
}

TEST(DracoFormat, TheDracoDecoderToolReadsTheFile) {
  if (std::system("command -v draco_decoder >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "draco_decoder (Debian package draco) is not installed";
  const Mesh mesh = loadTestMesh("cube.obj");
  const std::vector<Vec3> moved = movedPositions(mesh);
  ScratchDir dir("drc");
  writeBytes(dir / "f.drc", encodeFrame("draco", {}, mesh, {1, 0, moved, {}}));
  const std::string cmd =
      "draco_decoder -i '" + (dir / "f.drc") + "' -o '" + (dir / "f.obj") + "' >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  expectWithin(objPositions(dir / "f.obj"), moved, halfStep(moved, 14) + 0.5e-6);  // + its %f text
}

TEST(DracoFormat, ReaderTakesTheDracoEncoderToolsOutput) {
  if (std::system("command -v draco_encoder >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "draco_encoder (Debian package draco) is not installed";
  ScratchDir dir("drc");
  const std::string cmd = "draco_encoder -i '" + testdata("meshes/test_sphere.obj") + "' -o '" +
                          (dir / "s.drc") + "' >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  Diagnostics diag;
  const Mesh m = builtinFormats().byName("draco")->read(readText(dir / "s.drc"), "s.drc", diag);
  checkMesh(m, "s.drc");
  EXPECT_EQ(m.faceCount(), 224u);
  const Box b = boundingBox(m.positions);
  EXPECT_NEAR(b.max.y, 1.0, 1e-3);  // a unit sphere
}

TEST(DracoFormat, GarbageIsAnErrorNamingTheFile) {
  Diagnostics diag;
  try {
    builtinFormats().byName("draco")->read("DRACO and then nonsense", "g.drc", diag);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
    EXPECT_EQ(std::string(e.what()).rfind("g.drc: ", 0), 0u) << e.what();
  }
}

// |mesh| encoded by the Draco library itself with |method| at |speed|, with metadata (entries,
// a sub-metadata and a position attribute's) when |metadata|.
std::string dracoLibraryEncode(const Mesh& mesh, draco::MeshEncoderMethod method, int speed,
                               bool metadata) {
  draco::Mesh dm;
  dm.set_num_points(static_cast<uint32_t>(mesh.positions.size()));
  const std::vector<std::uint32_t> t = fanTriangles(mesh);
  for (size_t k = 0; k < t.size(); k += 3)
    dm.AddFace({draco::PointIndex(t[k]), draco::PointIndex(t[k + 1]), draco::PointIndex(t[k + 2])});
  draco::GeometryAttribute ga;
  ga.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false,
          sizeof(float) * 3, 0);
  const int id = dm.AddAttribute(ga, true, static_cast<uint32_t>(mesh.positions.size()));
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const float v[3] = {static_cast<float>(mesh.positions[i].x),
                        static_cast<float>(mesh.positions[i].y),
                        static_cast<float>(mesh.positions[i].z)};
    dm.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(static_cast<uint32_t>(i)), v);
  }
  if (metadata) {
    auto md = std::make_unique<draco::GeometryMetadata>();
    md->AddEntryString("name", "fcdeform test");
    md->AddEntryIntArray("ints", {1, 2, 3});
    auto sub = std::make_unique<draco::Metadata>();
    sub->AddEntryDouble("scale", 2.5);
    auto subsub = std::make_unique<draco::Metadata>();
    subsub->AddEntryInt("depth", 2);
    sub->AddSubMetadata("deeper", std::move(subsub));
    md->AddSubMetadata("sub", std::move(sub));
    md->AddSubMetadata("empty", std::make_unique<draco::Metadata>());
    dm.AddMetadata(std::move(md));
    auto am = std::make_unique<draco::AttributeMetadata>();
    am->AddEntryString("what", "positions");
    dm.AddAttributeMetadata(id, std::move(am));
  }
  draco::Encoder encoder;
  encoder.SetEncodingMethod(method);
  encoder.SetSpeedOptions(speed, speed);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 11);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(dm, &buffer);
  EXPECT_TRUE(status.ok()) << status.error_msg_string();
  return std::string(buffer.data(), buffer.size());
}

// The pre-check must take whatever Draco writes: both methods, every speed (the edgebreaker
// traversal is valence-coded at the slow speeds, plain at the fast ones), with metadata.
TEST(DracoFormat, ThePreCheckAcceptsWhatDracoWrites) {
  for (const char* name : {"spot.obj", "cube.obj", "test_sphere.obj", "cornell_box.obj"}) {
    const Mesh mesh = loadTestMesh(name);
    for (const auto method : {draco::MESH_SEQUENTIAL_ENCODING, draco::MESH_EDGEBREAKER_ENCODING})
      for (int speed : {0, 3, 5, 7, 10})
        for (bool metadata : {false, true}) {
          SCOPED_TRACE(std::string(name) + " method " + std::to_string(method) + " speed " +
                       std::to_string(speed) + (metadata ? " with metadata" : ""));
          const std::string bytes = dracoLibraryEncode(mesh, method, speed, metadata);
          const DracoCounts c = guardDracoFile(bytes, "d.drc");
          EXPECT_EQ(c.version_major, 2);
          EXPECT_EQ(c.version_minor, 2);
          EXPECT_EQ(c.method, method);
          EXPECT_EQ(c.faces, fanTriangles(mesh).size() / 3);
          Diagnostics diag;
          const Mesh back = builtinFormats().byName("draco")->read(bytes, "d.drc", diag);
          EXPECT_EQ(back.faceCount(), c.faces);
        }
  }
}

// The message guardDracoFile gives for |bytes|, or "accepted".
std::string dracoError(const std::string& bytes) {
  try {
    guardDracoFile(bytes, "d.drc");
    return "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid) << e.what();
    return e.what();
  }
}

// Fuzz findings draco-oom-*: a version 1.1 edgebreaker header whose 32-bit face count says
// 117 901 063 in a 193-byte file; Draco 1.5.5 reserved 1.4 GB for its corner table first.
TEST(DracoFormat, CountsTheFileCannotHoldAreRefusedBeforeDracoAllocates) {
  std::string v11 = std::string("DRACO") + '\1' + '\1' + '\1' + '\1' + std::string(2, '\0') + '\0' +
                    std::string(4, '\0') + std::string(8, '\7') + '\0' + std::string(4, '\7') +
                    std::string(4, '\0') + std::string(160, '\0');
  EXPECT_EQ(
      dracoError(v11),
      "d.drc: byte 12: the Draco header claims 117901063 faces, but the 160 bytes after the "
      "counts cannot encode that many: fcdeform reads at most 128 faces per byte of Draco data "
      "(damaged file?)");
  // A current edgebreaker file: the face count is a varint after the vertex count.
  const Mesh cube = loadTestMesh("cube.obj");
  std::string eb = dracoLibraryEncode(cube, draco::MESH_EDGEBREAKER_ENCODING, 10, false);
  ASSERT_EQ(dracoError(eb), "accepted");
  const std::size_t counts = 12;               // after the 11-byte header and the traversal type
  ASSERT_EQ(static_cast<int>(eb[counts]), 8);  // vertices
  ASSERT_EQ(static_cast<int>(eb[counts + 1]), 12);  // faces
  eb.replace(counts + 1, 1, "\xff\xff\xff\x0f");    // 33554431 faces
  EXPECT_EQ(dracoError(eb),
            "d.drc: byte 12: the Draco header claims 33554431 faces, but its 11 symbols make at "
            "most 22 (damaged file?)");
  std::string seq = dracoLibraryEncode(cube, draco::MESH_SEQUENTIAL_ENCODING, 10, false);
  ASSERT_EQ(dracoError(seq), "accepted");
  ASSERT_EQ(static_cast<int>(seq[11]), 12);  // faces, then points
  ASSERT_EQ(static_cast<int>(seq[12]), 8);
  seq.replace(12, 1, "\xff\xff\xff\x7f");  // 268435455 points
  EXPECT_NE(dracoError(seq).find("d.drc: byte 11: the Draco header claims 268435455 points"),
            std::string::npos);
  EXPECT_EQ(dracoError(std::string("DRACO\2\2\0\0\0\0", 11)),
            "d.drc: byte 7: the Draco file holds a point cloud, not a mesh");
  EXPECT_EQ(dracoError(std::string("DRACO\3\0\1\0\0\0", 11)),
            "d.drc: byte 5: Draco mesh bitstream version 3.0 (Draco 1.5.5 reads 1.0 to 2.2)");
  EXPECT_EQ(dracoError(std::string("DRACO\2\2\1\1\0", 10)),
            "d.drc: byte 9: truncated Draco file: it ends in the header");
}

}  // namespace
}  // namespace fcd::test
