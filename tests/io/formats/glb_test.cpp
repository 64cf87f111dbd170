// The glb read back by tinygltf (the same library wrote it, so the checks are on what glTF
// requires: the morph targets rebuild each frame, the animation switches them at frame / fps),
// plus the guard against libdraco's copy of tinygltf serving our calls.
#include "io/formats/glb/glb.h"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstring>

#include "core/error.h"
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

GlbRun writeAndLoad(const Mesh& mesh, const SequenceInfo& info) {
  auto writer = builtinFormats().byName("glb")->sequence_writer({});
  writer->begin(mesh, info, "a.glb");
  GlbRun run;
  for (int f = info.start; f <= info.end; f += info.step) {
    run.frames.push_back(movedPositions(mesh, f));
    writer->writeFrame({f, f / info.fps, run.frames.back(), {}});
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

TEST(GlbWriter, ASequencePastGltfsSizeLimitIsRefusedBeforeAnyFrame) {
  const Mesh mesh = loadTestMesh("cube.obj");
  auto writer = builtinFormats().byName("glb")->sequence_writer({});
  EXPECT_THROW(writer->begin(mesh, {1, 40000, 1, 24}, "big.glb"), Error);  // 6.4 GB of weights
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
