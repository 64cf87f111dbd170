// The glb read back by tinygltf (the same library wrote it, so the checks are on what glTF
// requires: the morph targets rebuild each frame, the animation switches them at frame / fps),
// plus the guard against libdraco's copy of tinygltf serving our calls.
#include "io/formats/glb/glb.h"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <tuple>

#include "core/error.h"
#include "deform/normals.h"
#include "io/format_test_util.h"
#include "io/mesh_encoding.h"

#include <tiny_gltf.h>

namespace fcd::test {
namespace {

template <typename T>
std::vector<T> accessorData(const tinygltf::Model& m, int index, int components) {
  const tinygltf::Accessor& a = m.accessors.at(static_cast<size_t>(index));
  const tinygltf::BufferView& v = m.bufferViews.at(static_cast<size_t>(a.bufferView));
  const auto& bytes = m.buffers.at(static_cast<size_t>(v.buffer)).data;
  std::vector<T> out(a.count * static_cast<size_t>(components));
  EXPECT_LE(v.byteOffset + a.byteOffset + out.size() * sizeof(T), bytes.size());
  std::memcpy(out.data(), bytes.data() + v.byteOffset + a.byteOffset, out.size() * sizeof(T));
  return out;
}

struct GlbRun {
  tinygltf::Model model;
  std::vector<std::vector<Vec3>> frames;
};

GlbRun writeAndLoad(const Mesh& mesh, const SequenceInfo& info,
                    const std::vector<Vec3>& normals = {}) {
  auto writer = builtinFormats().byName("glb")->sequence_writer(mesh, {});
  writer->begin(info, "a.glb");
  GlbRun run;
  for (std::size_t k = 0; k < info.frameCount(); ++k) {
    const double f = info.start + static_cast<double>(k) * info.step;
    run.frames.push_back(movedPositions(mesh, f));
    writer->writeFrame({f, f / info.fps, run.frames.back(), normals});
  }
  std::string bytes;
  ByteSink sink(bytes);
  writer->finish(sink);
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  EXPECT_TRUE(loader.LoadBinaryFromMemory(&run.model, &err, &warn,
                                          reinterpret_cast<const unsigned char*>(bytes.data()),
                                          static_cast<unsigned>(bytes.size())))
      << err;
  EXPECT_EQ(err, "");
  return run;
}

TEST(GlbWriter, MorphTargetsRebuildEveryFrame) {
  const Mesh mesh = loadTestMesh("cube.obj");
  const GlbRun run = writeAndLoad(mesh, {1, 9, 2, 24});  // frames 1, 3, 5, 7, 9
  const tinygltf::Model& m = run.model;
  ASSERT_EQ(m.meshes.size(), 1u);
  const tinygltf::Primitive& p = m.meshes[0].primitives.at(0);
  EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
  const auto rest = accessorData<float>(m, p.attributes.at("POSITION"), 3);
  ASSERT_EQ(rest.size(), 3 * mesh.positions.size());
  const auto indices = accessorData<uint32_t>(m, p.indices, 1);
  EXPECT_EQ(indices, fanTriangles(mesh));
  ASSERT_EQ(p.targets.size(), run.frames.size());
  for (size_t k = 0; k < p.targets.size(); ++k) {
    const auto delta = accessorData<float>(m, p.targets[k].at("POSITION"), 3);
    for (size_t i = 0; i < mesh.positions.size(); ++i)
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(rest[3 * i + static_cast<size_t>(c)] + delta[3 * i + static_cast<size_t>(c)],
                    run.frames[k][i][c], std::ldexp(std::fabs(run.frames[k][i][c]), -23) + 1e-7)
            << "target " << k << " vertex " << i;
  }
}

TEST(GlbWriter, TheAnimationSwitchesTargetKOnAtFrameKsTime) {
  const Mesh mesh = loadTestMesh("test_sphere.obj");
  const GlbRun run = writeAndLoad(mesh, {1, 6, 1, 24});
  const tinygltf::Model& m = run.model;
  ASSERT_EQ(m.animations.size(), 1u);
  const tinygltf::Animation& a = m.animations[0];
  ASSERT_EQ(a.channels.size(), 1u);
  EXPECT_EQ(a.channels[0].target_path, "weights");
  EXPECT_EQ(a.channels[0].target_node, 0);
  EXPECT_EQ(m.nodes.at(0).mesh, 0);
  const tinygltf::AnimationSampler& s = a.samplers.at(static_cast<size_t>(a.channels[0].sampler));
  EXPECT_EQ(s.interpolation, "LINEAR");
  const auto times = accessorData<float>(m, s.input, 1);
  const auto weights = accessorData<float>(m, s.output, 1);
  ASSERT_EQ(times.size(), 6u);
  ASSERT_EQ(weights.size(), 36u);
  for (size_t k = 0; k < 6; ++k) {
    EXPECT_FLOAT_EQ(times[k], static_cast<float>((k + 1) / 24.0));
    for (size_t t = 0; t < 6; ++t) EXPECT_EQ(weights[6 * k + t], t == k ? 1.0f : 0.0f);
  }
  EXPECT_EQ(m.accessors.at(static_cast<size_t>(s.input)).minValues.at(0), times.front());
  EXPECT_EQ(m.accessors.at(static_cast<size_t>(s.input)).maxValues.at(0), times.back());
}

// Subframes (issue 14): sample k's time is (start + k * step) / fps, and its target is named
// after its frame.
TEST(GlbWriter, SubframeTimesAreFrameOverFps) {
  const Mesh mesh = loadTestMesh("test_sphere.obj");
  const GlbRun run = writeAndLoad(mesh, {1, 2.5, 0.5, 24});
  const tinygltf::Animation& a = run.model.animations.at(0);
  const tinygltf::AnimationSampler& s = a.samplers.at(static_cast<size_t>(a.channels[0].sampler));
  const auto times = accessorData<float>(run.model, s.input, 1);
  ASSERT_EQ(times.size(), 4u);
  for (size_t k = 0; k < 4; ++k)
    EXPECT_EQ(times[k], static_cast<float>((1 + 0.5 * static_cast<double>(k)) / 24.0)) << k;
  const tinygltf::Value& names = run.model.meshes.at(0).extras.Get("targetNames");
  ASSERT_EQ(names.ArrayLen(), 4u);
  EXPECT_EQ(names.Get(1).Get<std::string>(), "frame 1.5");
  EXPECT_EQ(names.Get(2).Get<std::string>(), "frame 2");
}

TEST(GlbWriter, ASequencePastGltfsSizeLimitIsRefusedBeforeAnyFrame) {
  const Mesh mesh = loadTestMesh("cube.obj");
  auto writer = builtinFormats().byName("glb")->sequence_writer(mesh, {});
  EXPECT_THROW(writer->begin({1, 40000, 1, 24}, "big.glb"), Error);  // 6.4 GB of weights
}

// The mesh's corners in the order of the glb's triangle indices: fans around each face's first.
std::vector<Corner> fanCorners(const Mesh& mesh) {
  std::vector<Corner> out;
  for (size_t f = 0; f < mesh.faceCount(); ++f)
    for (uint32_t k = mesh.face_offsets[f] + 1; k + 1 < mesh.face_offsets[f + 1]; ++k)
      out.insert(out.end(),
                 {mesh.corners[mesh.face_offsets[f]], mesh.corners[k], mesh.corners[k + 1]});
  return out;
}

Vec3 unit(Vec3 v) {
  return (1 / length(v)) * v;
}

// fuze.obj has seams: 502 positions, 664 texture coordinates. Every triangle corner of the glb
// must carry its own corner's position, texture coordinate and normal, and the morph targets
// must rebuild the frame's normals.
TEST(GlbWriter, TextureCoordinatesAndNormalsFollowEveryCorner) {
  const Mesh mesh = loadTestMesh("fuze.obj");
  ASSERT_TRUE(mesh.hasTexcoords() && mesh.hasNormals());
  const std::vector<Vec3> moved = movedNormals(mesh);
  const GlbRun run = writeAndLoad(mesh, {1, 3, 1, 24}, moved);
  const tinygltf::Model& m = run.model;
  const tinygltf::Primitive& p = m.meshes.at(0).primitives.at(0);
  const auto positions = accessorData<float>(m, p.attributes.at("POSITION"), 3);
  const auto normals = accessorData<float>(m, p.attributes.at("NORMAL"), 3);
  const auto uvs = accessorData<float>(m, p.attributes.at("TEXCOORD_0"), 2);
  const auto indices = accessorData<uint32_t>(m, p.indices, 1);
  // One glTF vertex per position, plus one per further distinct (position, uv, normal) use.
  std::set<std::tuple<int, int, int>> uses;
  std::set<int> used;
  for (const Corner& c : mesh.corners) uses.insert({c.v, c.vt, c.vn}), used.insert(c.v);
  const size_t vertices = mesh.positions.size() + uses.size() - used.size();
  ASSERT_EQ(positions.size(), 3 * vertices);
  ASSERT_EQ(normals.size(), 3 * vertices);
  ASSERT_EQ(uvs.size(), 2 * vertices);
  const std::vector<Corner> corners = fanCorners(mesh);
  ASSERT_EQ(indices.size(), corners.size());
  std::vector<std::vector<float>> target_normals, target_positions;
  for (const auto& t : p.targets) {
    target_normals.push_back(accessorData<float>(m, t.at("NORMAL"), 3));
    target_positions.push_back(accessorData<float>(m, t.at("POSITION"), 3));
  }
  ASSERT_EQ(target_normals.size(), 3u);
  for (size_t k = 0; k < corners.size(); ++k) {
    const Corner& c = corners[k];
    const size_t g = indices[k];
    ASSERT_LT(g, vertices);
    // A position keeps its own index for its first use.
    if (g < mesh.positions.size()) {
      ASSERT_EQ(g, static_cast<size_t>(c.v));
    }
    const Vec3 pos = mesh.positions[c.v];
    const Vec2 uv = mesh.texcoords[c.vt];
    const Vec3 n = unit(mesh.normals[c.vn]);
    for (int a = 0; a < 3; ++a) {
      ASSERT_EQ(positions[3 * g + a], static_cast<float>(pos[a])) << "corner " << k;
      ASSERT_NEAR(normals[3 * g + a], n[a], 1e-7) << "corner " << k;
    }
    // glTF's v runs down the image, OBJ's up.
    ASSERT_EQ(uvs[2 * g], static_cast<float>(uv.x));
    ASSERT_EQ(uvs[2 * g + 1], static_cast<float>(1 - uv.y));
    for (size_t t = 0; t < 3; ++t) {
      const Vec3 want = unit(moved[c.vn]);
      for (int a = 0; a < 3; ++a) {
        ASSERT_NEAR(normals[3 * g + a] + target_normals[t][3 * g + a], want[a], 2e-7);
        ASSERT_NEAR(positions[3 * g + a] + target_positions[t][3 * g + a], run.frames[t][c.v][a],
                    std::ldexp(std::fabs(run.frames[t][c.v][a]), -22) + 1e-7);
      }
    }
  }
  for (size_t g = 0; g < vertices; ++g)
    EXPECT_NEAR(std::hypot(normals[3 * g], normals[3 * g + 1], normals[3 * g + 2]), 1.0, 1e-6);
}

// With --normals recompute the rest mesh's slots are zero: the glb's rest normals are the ones
// recomputed from the rest faces, as deform/normals.h makes them.
TEST(GlbWriter, ZeroRestNormalsAreRecomputedFromTheFaces) {
  const Mesh mesh = withVertexNormalSlots(loadTestMesh("spot.obj"));
  std::vector<Vec3> expected(mesh.positions.size());
  recomputeNormals(mesh, mesh.positions, expected);
  const GlbRun run = writeAndLoad(mesh, {1, 2, 1, 24});
  const tinygltf::Primitive& p = run.model.meshes.at(0).primitives.at(0);
  const auto normals = accessorData<float>(run.model, p.attributes.at("NORMAL"), 3);
  const auto indices = accessorData<uint32_t>(run.model, p.indices, 1);
  const std::vector<Corner> corners = fanCorners(mesh);
  for (size_t k = 0; k < corners.size(); ++k)
    for (int a = 0; a < 3; ++a)
      ASSERT_NEAR(normals[3 * indices[k] + a], expected[corners[k].v][a], 1e-7) << k;
  // Frames without normals keep the rest's: every target normal is zero.
  for (const auto& t : p.targets)
    for (float d : accessorData<float>(run.model, t.at("NORMAL"), 3)) ASSERT_EQ(d, 0.0f);
}

TEST(GlbWriter, AMeshWithoutTextureCoordinatesOrNormalsHasNeither) {
  const GlbRun run = writeAndLoad(loadTestMesh("cube.obj"), {1, 2, 1, 24});
  const tinygltf::Primitive& p = run.model.meshes.at(0).primitives.at(0);
  EXPECT_EQ(p.attributes.size(), 1u);
  EXPECT_EQ(p.targets.at(0).size(), 1u);
  EXPECT_EQ(run.model.accessors.size(), 2u + 2u + 2u);  // rest, indices, targets, animation
}

// libdraco.so carries an older tinygltf exporting the same symbols; whichever library is
// linked first serves both. This fails if draco::draco moves before TinyGLTF::TinyGLTF.
TEST(GlbWriter, TinygltfCallsResolveToLibtinygltf) {
  Dl_info info{};
  ASSERT_NE(dladdr(reinterpret_cast<void*>(&tinygltf::IsDataURI), &info), 0);
  ASSERT_NE(info.dli_fname, nullptr);
  EXPECT_NE(std::string(info.dli_fname).find("libtinygltf"), std::string::npos) << info.dli_fname;
}

}  // namespace
}  // namespace fcd::test
