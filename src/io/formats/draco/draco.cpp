#include "io/formats/draco/draco.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"
#include "core/frame_number.h"
#include "io/formats/draco/draco_guard.h"
#include "io/mesh_encoding.h"
#include "io/mesh_limits.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/compression/mesh/mesh_edgebreaker_decoder.h>
#include <draco/compression/mesh/mesh_sequential_decoder.h>
#include <draco/mesh/mesh.h>

namespace fcd {

namespace {

// Reads one attribute per point as |n| doubles, or nothing when |type| is absent. 8-bit values
// that Draco does not mark normalised (colours) are scaled to [0, 1].
std::vector<double> pointValues(const draco::Mesh& m, draco::GeometryAttribute::Type type, int n,
                                const std::string& label) {
  const draco::PointAttribute* att = m.GetNamedAttribute(type);
  if (!att || att->num_components() < n) return {};
  // Draco converts a bool component by loading its byte as a bool, undefined for a byte that is
  // neither 0 nor 1 (found by fuzzing); no geometry is boolean anyway.
  if (att->data_type() == draco::DT_BOOL)
    fail(ErrorKind::DataInvalid, label,
         "the Draco " + draco::GeometryAttribute::TypeToString(type) +
             " attribute is of type bool, which fcdeform does not read");
  std::vector<double> out;
  out.reserve(static_cast<size_t>(m.num_points()) * static_cast<size_t>(n));
  std::array<float, 4> v{};
  const float scale = att->data_type() == draco::DT_UINT8 && !att->normalized() ? 1.0f / 255 : 1.0f;
  for (draco::PointIndex p(0); p < m.num_points(); ++p) {
    const draco::AttributeValueIndex index = att->mapped_index(p);
    if (index.value() >= att->size() ||
        !att->ConvertValue<float>(index, static_cast<int8_t>(n), v.data()))
      fail(ErrorKind::DataInvalid, label, "a Draco attribute value cannot be read");
    for (int k = 0; k < n; ++k) out.push_back(v[static_cast<size_t>(k)] * scale);
  }
  return out;
}

// Draco's mesh decoder of |Base|, stopped before it allocates the attribute values when they
// would take more than |allowance| bytes: vertices x components x (value size + 4 for Draco's
// integer copy), known once the attribute descriptors are read and before any value is.
template <class Base>
class AttributeBoundedDecoder final : public Base {
 public:
  explicit AttributeBoundedDecoder(std::uint64_t allowance) : allowance_(allowance) {}
  std::uint64_t refused = 0;  // the bytes it would have taken, when it stopped

 protected:
  bool DecodeAllAttributes() override {
    const draco::PointCloud* pc = this->point_cloud();
    std::uint64_t per_point = 0;
    for (int32_t i = 0; i < pc->num_attributes(); ++i) {
      const draco::PointAttribute* a = pc->attribute(i);
      const int32_t size = draco::DataTypeLength(a->data_type());
      per_point += std::uint64_t{a->num_components()} *
                   static_cast<std::uint64_t>(std::max<int32_t>(size, 0) + 4);
    }
    const std::uint64_t need = per_point * pc->num_points();
    if (need > allowance_) {
      refused = need;
      return false;
    }
    return Base::DecodeAllAttributes();
  }

 private:
  std::uint64_t allowance_;
};

Mesh readDraco(std::string_view bytes, const std::string& label, Diagnostics&, const MappedBytes&) {
  // The counts before Draco sizes its tables from them, the attributes before it allocates them.
  const DracoCounts counts = guardDracoFile(bytes, label);
  const std::uint64_t allowance =
      std::min(memoryBudgetBytes(),
               std::max(kMinDracoAttributeBytes, kMaxDracoAttributeBytesPerByte * bytes.size()));
  std::unique_ptr<draco::MeshDecoder> decoder;
  const std::uint64_t* refused = nullptr;
  if (counts.method == 0) {
    auto d = std::make_unique<AttributeBoundedDecoder<draco::MeshSequentialDecoder>>(allowance);
    refused = &d->refused;
    decoder = std::move(d);
  } else {
    auto d = std::make_unique<AttributeBoundedDecoder<draco::MeshEdgebreakerDecoder>>(allowance);
    refused = &d->refused;
    decoder = std::move(d);
  }
  draco::DecoderBuffer buffer;
  buffer.Init(bytes.data(), bytes.size());
  const draco::DecoderOptions options;
  auto decoded = std::make_unique<draco::Mesh>();
  const draco::Status status = decoder->Decode(options, &buffer, decoded.get());
  if (*refused)
    fail(ErrorKind::DataInvalid, label,
         "the Draco attributes of " + std::to_string(decoded->num_points()) +
             " vertices would take " + std::to_string(*refused >> 20) + " MiB, more than the " +
             std::to_string(allowance >> 20) + " MiB fcdeform allows for a file of " +
             std::to_string(bytes.size()) + " bytes (damaged file?)");
  if (!status.ok())
    fail(ErrorKind::DataInvalid, label, "Draco could not decode it: " + status.error_msg_string());
  const draco::Mesh& dm = *decoded;
  const std::vector<double> pos = pointValues(dm, draco::GeometryAttribute::POSITION, 3, label);
  if (pos.empty())
    fail(ErrorKind::DataInvalid, label, "the Draco mesh has no 3-component positions");
  const std::vector<double> nor = pointValues(dm, draco::GeometryAttribute::NORMAL, 3, label);
  const std::vector<double> uv = pointValues(dm, draco::GeometryAttribute::TEX_COORD, 2, label);
  const std::vector<double> col = pointValues(dm, draco::GeometryAttribute::COLOR, 3, label);
  Mesh mesh;
  const size_t points = dm.num_points();
  for (size_t p = 0; p < points; ++p) {
    mesh.positions.push_back({pos[3 * p], pos[3 * p + 1], pos[3 * p + 2]});
    if (!nor.empty()) {
      mesh.normals.push_back({nor[3 * p], nor[3 * p + 1], nor[3 * p + 2]});
      mesh.normal_vertex.push_back(static_cast<int32_t>(p));
    }
    if (!uv.empty()) mesh.texcoords.push_back({uv[2 * p], uv[2 * p + 1]});
    if (!col.empty()) mesh.colors.push_back({col[3 * p], col[3 * p + 1], col[3 * p + 2]});
  }
  for (draco::FaceIndex f(0); f < dm.num_faces(); ++f) {
    for (const draco::PointIndex& p : dm.face(f)) {
      if (p.value() >= points)
        fail(ErrorKind::DataInvalid, label, "a Draco face names a point past the end");
      const auto i = static_cast<int32_t>(p.value());
      mesh.corners.push_back({i, uv.empty() ? -1 : i, nor.empty() ? -1 : i});
    }
    mesh.face_offsets.push_back(static_cast<uint32_t>(mesh.corners.size()));
  }
  if (mesh.faceCount() == 0) fail(ErrorKind::DataInvalid, label, "the Draco mesh has no faces");
  return mesh;
}

int addAttribute(draco::Mesh& dm, draco::GeometryAttribute::Type type,
                 std::span<const Vec3> values) {
  draco::GeometryAttribute ga;
  ga.Init(type, nullptr, 3, draco::DT_FLOAT32, false, sizeof(float) * 3, 0);
  const int id = dm.AddAttribute(ga, true, static_cast<uint32_t>(values.size()));
  draco::PointAttribute* att = dm.attribute(id);
  for (size_t i = 0; i < values.size(); ++i) {
    const std::array<float, 3> v{static_cast<float>(values[i].x), static_cast<float>(values[i].y),
                                 static_cast<float>(values[i].z)};
    att->SetAttributeValue(draco::AttributeValueIndex(static_cast<uint32_t>(i)), v.data());
  }
  return id;
}

class DracoEncoder final : public FrameEncoder {
 public:
  DracoEncoder(const Mesh& rest, const FormatOptions& o)
      : rest_(rest),
        triangles_(fanTriangles(rest)),
        bits_(o.get("draco-bits")),
        speed_(o.get("draco-speed")) {}

  void encode(const FrameView& frame, ByteSink& sink) const override {
    draco::Mesh dm;
    dm.set_num_points(static_cast<uint32_t>(frame.positions.size()));
    for (size_t t = 0; t < triangles_.size(); t += 3)
      dm.AddFace({draco::PointIndex(triangles_[t]), draco::PointIndex(triangles_[t + 1]),
                  draco::PointIndex(triangles_[t + 2])});
    addAttribute(dm, draco::GeometryAttribute::POSITION, frame.positions);
    const std::vector<Vec3> normals = normalsPerVertex(rest_, frame.normals);
    if (!normals.empty()) addAttribute(dm, draco::GeometryAttribute::NORMAL, normals);

    draco::Encoder encoder;
    encoder.SetEncodingMethod(draco::MESH_SEQUENTIAL_ENCODING);  // keeps the vertex order
    encoder.SetSpeedOptions(speed_, speed_);
    if (bits_ > 0) encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, bits_);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, 10);
    draco::EncoderBuffer buffer;
    const draco::Status status = encoder.EncodeMeshToBuffer(dm, &buffer);
    if (!status.ok())
      fail(ErrorKind::DataInvalid, "frame " + frameText(frame.frame),
           "Draco could not encode the mesh: " + status.error_msg_string());
    sink.append(std::string_view(buffer.data(), buffer.size()));
  }

 private:
  const Mesh& rest_;
  std::vector<std::uint32_t> triangles_;  // fans of the rest mesh's faces
  int bits_, speed_;
};

}  // namespace

FormatDescriptor dracoFormat() {
  FormatDescriptor f;
  f.name = "draco";
  f.extensions = {"drc"};
  f.title = "Draco";
  f.looks_like = [](std::string_view bytes) { return bytes.substr(0, 5) == "DRACO"; };
  f.summary = "Google Draco, one compressed file per frame, triangles, vertex order kept";
  f.options = {{.name = "draco-bits",
                .default_value = 14,
                .min = 0,
                .max = 30,
                .help = "Position quantisation bits, 0 for none"},
               {.name = "draco-speed",
                .default_value = 5,
                .min = 0,
                .max = 10,
                .help = "Encoding speed: 0 (smallest file) to 10 (fastest)"}};
  f.carries = {.faces = true,
               .texcoords = false,
               .corner_normals = false,
               .vertex_normals = true,
               .shared_vertices = true,
               .groups = false,
               .colors = false};
  f.reader = readDraco;
  f.frame_encoder = encoderFor<DracoEncoder>;
  return f;
}

}  // namespace fcd
