#include "io/formats/glb/glb.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "io/formats/glb/glb_vertices.h"

#include <tiny_gltf.h>

namespace fcd {

namespace {

constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// The model's JSON through tinygltf; the binary chunk is written straight from the writer's
// arrays, piece by piece, so that a long sequence is never copied (tinygltf would copy it
// three times) and a signal stops it within one piece.
class GlbBuilder {
 public:
  GlbBuilder() {
    model_.asset.version = "2.0";
    model_.asset.generator = "fcdeform";
    model_.buffers.emplace_back();
  }

  // Adds |count| elements of |components| floats (or uint32 when |indices|) as one accessor
  // in its own buffer view; min and max per component for the float accessors that need them
  // (|known_min| and |known_max| when they are known already). |data| must outlive write();
  // null with |fill| for bytes made as they are written.
  int add(const void* data, std::size_t count, int components, bool indices, int target,
          bool bounds, const float* known_min = nullptr, const float* known_max = nullptr,
          std::function<void(ByteSink&)> fill = {}) {
    const std::size_t bytes = count * static_cast<std::size_t>(components) * 4;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = size_;
    view.byteLength = bytes;
    view.target = target;
    pieces_.push_back({static_cast<const char*>(data), bytes, std::move(fill)});
    size_ += bytes;
    model_.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(model_.bufferViews.size() - 1);
    a.componentType =
        indices ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT : TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = components == 3   ? TINYGLTF_TYPE_VEC3
             : components == 2 ? TINYGLTF_TYPE_VEC2
                               : TINYGLTF_TYPE_SCALAR;
    a.count = count;
    if (bounds && known_min) {
      a.minValues.assign(known_min, known_min + components);
      a.maxValues.assign(known_max, known_max + components);
    } else if (bounds) {
      const auto* f = static_cast<const float*>(data);
      a.minValues.assign(static_cast<size_t>(components), std::numeric_limits<double>::infinity());
      a.maxValues.assign(static_cast<size_t>(components), -std::numeric_limits<double>::infinity());
      for (std::size_t i = 0; i < count * static_cast<size_t>(components); ++i) {
        const size_t k = i % static_cast<size_t>(components);
        a.minValues[k] = std::min(a.minValues[k], static_cast<double>(f[i]));
        a.maxValues[k] = std::max(a.maxValues[k], static_cast<double>(f[i]));
      }
    }
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size() - 1);
  }

  // The GLB container (glTF 2.0, section 4.4): a 12-byte header, the JSON chunk padded with
  // spaces, the binary chunk (every piece is a multiple of 4 bytes).
  void write(ByteSink& out) {
    std::ostringstream text;
    tinygltf::TinyGLTF gltf;
    if (!gltf.WriteGltfSceneToStream(&model_, text, false, false))
      fail(ErrorKind::IoError, "glb", "tinygltf could not write the glTF JSON");
    // tinygltf wrote the (empty) buffer as a data URI; in a glb it is the binary chunk.
    nlohmann::json j = nlohmann::json::parse(text.str());
    j["buffers"] = nlohmann::json::array({{{"byteLength", size_}}});
    std::string json = j.dump();
    json.append((4 - json.size() % 4) % 4, ' ');
    auto u32 = [&](std::uint64_t v) {
      char b[4];
      for (int i = 0; i < 4; ++i) b[i] = static_cast<char>((v >> (8 * i)) & 0xff);
      out.append(std::string_view(b, 4));
    };
    out.append("glTF");
    u32(2);
    u32(12 + 8 + json.size() + 8 + size_);
    u32(json.size());
    u32(0x4E4F534A);  // "JSON"
    out.append(json);
    u32(size_);
    u32(0x004E4942);  // "BIN\0"
    for (const Piece& p : pieces_) {
      if (p.fill) {
        p.fill(out);
        continue;
      }
      for (std::size_t at = 0; at < p.bytes; at += ByteSink::kChunk)
        out.append(std::string_view(p.data + at, std::min(ByteSink::kChunk, p.bytes - at)));
    }
    out.flush();
  }

  tinygltf::Model& model() { return model_; }

 private:
  struct Piece {
    const char* data;
    std::size_t bytes;
    std::function<void(ByteSink&)> fill;
  };
  tinygltf::Model model_;
  std::vector<Piece> pieces_;
  std::uint64_t size_ = 0;
};

class GlbWriter final : public SequenceWriter {
 public:
  // The glTF vertices and the rest attributes depend on the rest mesh alone.
  GlbWriter(const Mesh& rest, const FormatOptions&)
      : vertices_(glbVertices(rest)), has_normals_(rest.hasNormals()), slots_(rest.normals.size()) {
    for (const std::uint32_t v : vertices_.position) {
      const Vec3& p = rest.positions[v];
      rest_.insert(rest_.end(),
                   {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
    }
    // glTF's texture coordinates start at the image's top left, OBJ's at its bottom left.
    if (rest.hasTexcoords())
      for (const std::int32_t t : vertices_.texcoord) {
        const Vec2 uv = t >= 0 ? rest.texcoords[static_cast<std::size_t>(t)] : Vec2{0, 1};
        texcoords_.insert(texcoords_.end(),
                          {static_cast<float>(uv.x), static_cast<float>(1 - uv.y)});
      }
    if (has_normals_)
      for (const Vec3& n : glbRestNormals(rest, vertices_))
        rest_normals_.insert(rest_normals_.end(), {static_cast<float>(n.x), static_cast<float>(n.y),
                                                   static_cast<float>(n.z)});
  }

  void begin(const SequenceInfo& info, const std::string& label) override {
    info_ = info;
    const std::size_t points = vertices_.size();
    // glb chunk lengths are uint32: refuse before the first frame rather than at the end.
    const double frames = static_cast<double>(info.frameCount());
    const double per_vertex =
        12.0 * (has_normals_ ? 2 : 1) * (frames + 1) + (texcoords_.empty() ? 0.0 : 8.0);
    const double bytes = per_vertex * static_cast<double>(points) +
                         4.0 * vertices_.triangles.size() + 4.0 * frames * (frames + 1);
    if (bytes > 4.0e9)
      fail(ErrorKind::Usage, label,
           "a glb of " + std::to_string(info.frameCount()) + " frames of " +
               std::to_string(points) +
               " vertices would pass glTF's 4 GB limit (split the frame range)");
    deltas_.assign(info.frameCount() * rest_.size(), 0.0f);
    normal_deltas_.assign(info.frameCount() * rest_normals_.size(), 0.0f);
    bounds_.assign(info.frameCount() * 6, 0.0f);
  }

  void writeFrame(const FrameView& frame) override {
    const std::size_t k = info_.indexOf(frame.frame);
    float* d = deltas_.data() + k * rest_.size();
    float* lo = bounds_.data() + 6 * k;
    float* hi = lo + 3;
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::numeric_limits<float>::infinity();
      hi[c] = -std::numeric_limits<float>::infinity();
    }
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
      const Vec3& p = frame.positions[vertices_.position[i]];
      // The difference of the float32 values, so that rest + delta is the float32 position.
      d[3 * i] = static_cast<float>(p.x) - rest_[3 * i];
      d[3 * i + 1] = static_cast<float>(p.y) - rest_[3 * i + 1];
      d[3 * i + 2] = static_cast<float>(p.z) - rest_[3 * i + 2];
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], d[3 * i + c]);
        hi[c] = std::max(hi[c], d[3 * i + c]);
      }
    }
    if (has_normals_ && frame.normals.size() == slots_) writeNormals(frame, k);
  }
  void finish(ByteSink& out) override {
    GlbBuilder b;
    build(b);
    b.write(out);
  }

 private:
  // Target normals are the frame's unit normal minus the rest normal, as float32 values, so
  // that rest + delta is the float32 unit normal; a vertex without a slot, or a normal that
  // cannot be made unit, keeps the rest normal.
  void writeNormals(const FrameView& frame, std::size_t k) {
    float* d = normal_deltas_.data() + k * rest_normals_.size();
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
      const std::int32_t slot = vertices_.normal[i];
      if (slot < 0) continue;
      const Vec3 n = frame.normals[static_cast<std::size_t>(slot)];
      const double len = length(n);
      if (!(len > 0) || !std::isfinite(len)) continue;
      const Vec3 u = (1 / len) * n;
      d[3 * i] = static_cast<float>(u.x) - rest_normals_[3 * i];
      d[3 * i + 1] = static_cast<float>(u.y) - rest_normals_[3 * i + 1];
      d[3 * i + 2] = static_cast<float>(u.z) - rest_normals_[3 * i + 2];
    }
  }

  void build(GlbBuilder& b) {
    const std::size_t points = vertices_.size(), frames = info_.frameCount();
    const std::vector<std::uint32_t>& triangles = vertices_.triangles;
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes["POSITION"] = b.add(rest_.data(), points, 3, false, kArrayBuffer, true);
    prim.indices = b.add(triangles.data(), triangles.size(), 1, true, kElementArrayBuffer, false);
    // After the indices, so that a mesh without either keeps the accessors it had.
    if (!rest_normals_.empty())
      prim.attributes["NORMAL"] =
          b.add(rest_normals_.data(), points, 3, false, kArrayBuffer, false);
    if (!texcoords_.empty())
      prim.attributes["TEXCOORD_0"] =
          b.add(texcoords_.data(), points, 2, false, kArrayBuffer, false);
    tinygltf::Mesh mesh;
    std::vector<tinygltf::Value> names;
    for (std::size_t k = 0; k < frames; ++k) {
      const int acc = b.add(deltas_.data() + k * rest_.size(), points, 3, false, kArrayBuffer, true,
                            bounds_.data() + 6 * k, bounds_.data() + 6 * k + 3);
      std::map<std::string, int> target{{"POSITION", acc}};
      if (!rest_normals_.empty())
        target["NORMAL"] = b.add(normal_deltas_.data() + k * rest_normals_.size(), points, 3, false,
                                 kArrayBuffer, false);
      prim.targets.push_back(target);
      names.emplace_back("frame " + frameText(info_.frameAt(k)));
    }
    mesh.primitives.push_back(prim);
    mesh.weights.assign(frames, 0.0);
    mesh.extras = tinygltf::Value(tinygltf::Value::Object{{"targetNames", tinygltf::Value(names)}});
    // Frame k's time, and weights that are one for target k at that time, zero elsewhere
    // (made row by row as they are written: frames x frames floats).
    times_.resize(frames);
    for (std::size_t k = 0; k < frames; ++k)
      times_[k] = static_cast<float>(info_.frameAt(k) / info_.fps);
    tinygltf::AnimationSampler sampler;
    sampler.input = b.add(times_.data(), frames, 1, false, 0, true);
    sampler.output = b.add(nullptr, frames * frames, 1, false, 0, false, nullptr, nullptr,
                           [frames](ByteSink& out) {
                             std::string row(frames * 4, '\0');
                             const float one = 1.0f;
                             for (std::size_t k = 0; k < frames; ++k) {
                               if (k > 0) std::memset(row.data() + 4 * (k - 1), 0, 4);
                               std::memcpy(row.data() + 4 * k, &one, 4);
                               out.append(row);
                             }
                           });
    sampler.interpolation = "LINEAR";
    tinygltf::AnimationChannel channel;
    channel.sampler = 0;
    channel.target_node = 0;
    channel.target_path = "weights";
    tinygltf::Animation anim;
    anim.name = "fcdeform";
    anim.samplers.push_back(sampler);
    anim.channels.push_back(channel);

    tinygltf::Model& m = b.model();
    mesh.name = "fcdeform";
    m.meshes.push_back(mesh);
    tinygltf::Node node;
    node.mesh = 0;
    node.name = "fcdeform";
    m.nodes.push_back(node);
    m.animations.push_back(anim);
    tinygltf::Scene scene;
    scene.nodes.push_back(0);
    m.scenes.push_back(scene);
    m.defaultScene = 0;
  }

  GlbVertices vertices_;
  bool has_normals_;
  std::size_t slots_;
  SequenceInfo info_;
  std::vector<float> rest_, deltas_;
  std::vector<float> texcoords_;                     // per glTF vertex, or empty
  std::vector<float> rest_normals_, normal_deltas_;  // per glTF vertex, or empty
  std::vector<float> times_;
  std::vector<float> bounds_;  // per frame: the deltas' min x, y, z and max x, y, z
};

}  // namespace

FormatDescriptor glbFormat() {
  FormatDescriptor f;
  f.name = "glb";
  f.extensions = {"glb"};
  f.title = "GLB";
  f.looks_like = [](std::string_view bytes) { return bytes.substr(0, 4) == "glTF"; };
  f.summary = "glTF 2.0 binary, the whole sequence as morph targets with an animation (tinygltf)";
  f.carries = {.faces = true,
               .texcoords = true,
               .corner_normals = true,
               .vertex_normals = true,
               .shared_vertices = true,
               .groups = false,
               .colors = false};
  f.sequence_writer = encoderFor<GlbWriter>;
  return f;
}

}  // namespace fcd
