#include "io/formats/ply/ply_direct.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <iterator>
#include <optional>
#include <type_traits>
#include <utility>

#include "core/memory_pages.h"
#include "io/byte_order.h"
#include "io/formats/ply/ply_fans.h"
#include "io/mesh_limits.h"

namespace fcd {

namespace {

// Where a kept vertex property goes, as OpenMesh's PLY reader assigns it (a later property of
// the same slot overwrites an earlier one, as there).
enum Slot { kX, kY, kZ, kNx, kNy, kNz, kU, kV, kRed, kGreen, kBlue, kAlpha, kNone };

int slotOf(const PlyProperty& p) {
  const std::string& n = p.name;
  if (p.role == Role::kFloat) {
    if (n == "x") return kX;
    if (n == "y") return kY;
    if (n == "z") return kZ;
    if (n == "nx") return kNx;
    if (n == "ny") return kNy;
    if (n == "nz") return kNz;
    if (n == "u" || n == "s") return kU;
    return kV;  // v or t
  }
  if (p.role == Role::kColor) {
    if (n == "red" || n == "diffuse_red") return kRed;
    if (n == "green" || n == "diffuse_green") return kGreen;
    if (n == "blue" || n == "diffuse_blue") return kBlue;
    return kAlpha;
  }
  return kNone;
}

struct Field {
  std::size_t offset;  // in the record
  int slot;
  ScalarType type;
};

float floatAt(const char* p, const ScalarType& t, bool big) {
  if (t.size == 4) return readF32(p, big);
  std::uint64_t u;
  std::memcpy(&u, p, 8);
  if (big != (std::endian::native == std::endian::big)) u = __builtin_bswap64(u);
  return static_cast<float>(std::bit_cast<double>(u));  // OpenMesh reads a double into a float
}

// OpenMesh's colour channel: an int (a float32 times 255, truncated, or the integer read), then
// its low byte. False for a float whose product has no int (undefined behaviour there).
bool colorByte(const char* p, const ScalarType& t, bool big, unsigned char& out) {
  if (t.is_float) {
    const float scaled = readF32(p, big) * 255.0f;
    if (!(std::fabs(scaled) < 2147483648.0f)) return false;
    out = static_cast<unsigned char>(static_cast<int>(scaled));
    return true;
  }
  out = static_cast<unsigned char>(readInteger(p, t, big) & 0xff);
  return true;
}

// The most corners a face may have here: up to 17, OpenMesh's corner-pair limit cannot be
// reached (8 pairs per corner at most), so the guard's FaceCornerPairs check always passes.
constexpr std::int64_t kMaxCorners = 17;

// The values f(0), f(1), ... f(n - 1) as a range, so that a vector is built from them in place,
// each element written once.
template <typename F>
class Generated {
 public:
  using iterator_category = std::random_access_iterator_tag;
  using value_type = std::invoke_result_t<const F&, std::size_t>;
  using difference_type = std::ptrdiff_t;
  using pointer = const value_type*;
  using reference = value_type;

  Generated(const F& f, std::size_t i) : f_(&f), i_(i) {}
  value_type operator*() const { return (*f_)(i_); }
  Generated& operator++() {
    ++i_;
    return *this;
  }
  Generated operator++(int) {
    Generated old = *this;
    ++i_;
    return old;
  }
  Generated& operator--() {
    --i_;
    return *this;
  }
  Generated& operator+=(difference_type d) {
    i_ = static_cast<std::size_t>(static_cast<difference_type>(i_) + d);
    return *this;
  }
  difference_type operator-(const Generated& o) const {
    return static_cast<difference_type>(i_) - static_cast<difference_type>(o.i_);
  }
  bool operator==(const Generated& o) const { return i_ == o.i_; }

 private:
  const F* f_;
  std::size_t i_;
};

// |v| (empty, its room reserved) becomes f(0) ... f(n - 1).
template <typename T, typename F>
void assignGenerated(std::vector<T>& v, std::size_t n, const F& f) {
  v.assign(Generated<F>(f, 0), Generated<F>(f, n));
}

class DirectReader {
 public:
  DirectReader(std::string_view bytes, const PlyHeader& h, const OpenMeshInput& input)
      : bytes_(bytes), big_(h.format == "binary_big_endian"), vertices_(*input.vertices) {}
  DirectReader(const DirectReader&) = delete;
  DirectReader& operator=(const DirectReader&) = delete;

  bool vertices(const PlyElement& e, std::size_t& p, Mesh& mesh) {
    std::vector<Field> fields;
    std::size_t record = 0;
    bool normals = false, texcoords = false, colors = false;
    for (const PlyProperty& q : e.properties) {
      if (q.list) return false;
      const int slot = slotOf(q);
      if (slot != kNone) fields.push_back({record, slot, q.type});
      normals = normals || (slot >= kNx && slot <= kNz);
      texcoords = texcoords || slot == kU || slot == kV;
      colors = colors || (slot >= kRed && slot <= kAlpha);
      record += q.type.size;
    }
    normals_ = normals;
    texcoords_ = texcoords;
    // The records fill the arrays while the faces are read.
    fill(fields, record, normals, texcoords, colors, e.count, bytes_.data() + p, mesh);
    p += e.count * record;
    return true;
  }

  bool facesJoin(const Mesh& mesh) const {
    return joined_ ? *joined_ : facesJoinAsGiven(mesh.face_offsets, indices_, vertices_);
  }

  // Waits for the vertex records; false where a float colour had no 8-bit value.
  bool finish() {
    group_.wait();
    return ok_;
  }

  ~DirectReader() { group_.wait(); }

  // Each array is written once, element by element as it is built (a vector resized first
  // would be cleared first), an array a task, while the faces are read on the other threads.
  void fill(const std::vector<Field>& fields, std::size_t record, bool normals, bool texcoords,
            bool colors, std::size_t n, const char* base, Mesh& mesh) {
    // The fields of slots [lo, hi) in file order (a later one of a slot overwrites).
    const auto of = [&](int lo, int hi) {
      std::vector<Field> out;
      for (const Field& f : fields)
        if (f.slot >= lo && f.slot < hi) out.push_back(f);
      return out;
    };
    const bool big = big_;
    // The float slots of |some| in record |i|, 0 where a component is missing.
    const auto floats = [base, record, big](const std::vector<Field>& some, std::size_t i) {
      std::array<float, 8> s{};
      const char* rec = base + i * record;
      for (const Field& f : some)
        s[static_cast<std::size_t>(f.slot)] = floatAt(rec + f.offset, f.type, big);
      return s;
    };
    group_.run([xyz = of(kX, kNx), floats, n, &mesh] {
      reserveOnHugePages(mesh.positions, n);
      assignGenerated(mesh.positions, n, [&](std::size_t i) {
        const std::array<float, 8> s = floats(xyz, i);
        return Vec3{s[kX], s[kY], s[kZ]};
      });
    });
    if (normals) {
      group_.run([nxyz = of(kNx, kU), floats, n, &mesh] {
        reserveOnHugePages(mesh.normals, n);
        assignGenerated(mesh.normals, n, [&](std::size_t i) {
          const std::array<float, 8> s = floats(nxyz, i);
          return Vec3{s[kNx], s[kNy], s[kNz]};
        });
        reserveOnHugePages(mesh.normal_vertex, n);
        assignGenerated(mesh.normal_vertex, n,
                        [](std::size_t i) { return static_cast<std::int32_t>(i); });
      });
    }
    if (texcoords) {
      group_.run([uv = of(kU, kRed), floats, n, &mesh] {
        reserveOnHugePages(mesh.texcoords, n);
        assignGenerated(mesh.texcoords, n, [&](std::size_t i) {
          const std::array<float, 8> s = floats(uv, i);
          return Vec2{s[kU], s[kV]};
        });
      });
    }
    if (colors) {
      group_.run([this, rgba = of(kRed, kNone), base, record, big, n, &mesh] {
        const float scale = 1.0f / 255.0f;  // as OpenMesh's color_cast from 8-bit colours
        bool ok = true;
        reserveOnHugePages(mesh.colors, n);
        assignGenerated(mesh.colors, n, [&](std::size_t i) {
          const char* rec = base + i * record;
          unsigned char c[4] = {0, 0, 0, 255};
          for (const Field& f : rgba)
            ok = colorByte(rec + f.offset, f.type, big, c[f.slot - kRed]) && ok;
          return Vec3{static_cast<float>(c[0] * scale), static_cast<float>(c[1] * scale),
                      static_cast<float>(c[2] * scale)};
        });
        if (!ok) ok_ = false;
      });
    }
  }

  bool faces(const PlyElement& e, std::size_t& p, Mesh& mesh) {
    const PlyProperty& only = e.properties.front();
    // The usual face: a uchar count and 32-bit indices, nothing else; often only triangles.
    const bool usual = e.properties.size() == 1 && only.role == Role::kIndices &&
                       only.count_type.size == 1 && only.type.size == 4;
    const bool is_signed = only.type.is_signed;
    if (usual && (big_ ? (is_signed ? triangles<true, true>(e.count, p, mesh)
                                    : triangles<true, false>(e.count, p, mesh))
                       : (is_signed ? triangles<false, true>(e.count, p, mesh)
                                    : triangles<false, false>(e.count, p, mesh))))
      return true;
    reserveOnHugePages(mesh.face_offsets, e.count + 1);
    reserveOnHugePages(mesh.corners, e.count * 3);
    reserveOnHugePages(indices_, e.count * 3);
    const bool vt = texcoords_, vn = normals_;
    const auto corner = [&](std::int64_t v) {
      const auto i = static_cast<std::int32_t>(v);
      mesh.corners.push_back({i, vt ? i : -1, vn ? i : -1});
      indices_.push_back(static_cast<std::uint32_t>(v));
    };
    if (usual) {
      return big_ ? (is_signed ? usualFaces<true, true>(e.count, p, mesh)
                               : usualFaces<true, false>(e.count, p, mesh))
                  : (is_signed ? usualFaces<false, true>(e.count, p, mesh)
                               : usualFaces<false, false>(e.count, p, mesh));
    }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      if (!record(e, p, [&](std::int64_t n, const char* at, const ScalarType& t) {
            if (n < 3 || n > kMaxCorners) return false;
            for (std::int64_t k = 0; k < n; ++k) {
              const std::int64_t v =
                  readInteger(at + k * static_cast<std::int64_t>(t.size), t, big_);
              if (v < 0 || static_cast<std::uint64_t>(v) >= vertices_) return false;
              corner(v);
            }
            return true;
          }))
        return false;
      mesh.face_offsets.push_back(static_cast<std::uint32_t>(mesh.corners.size()));
    }
    return true;
  }

  // Only triangles, each a 13-byte record (a count of 3, three 32-bit indices): face i is at
  // p + 13 i, so that parts of the faces are read side by side, and the fan check's wedges come
  // straight from the file rather than from a copy of the indices. False (nothing read) where
  // a record is anything else, for usualFaces to read them one by one.
  template <bool kBig, bool kSigned>
  bool triangles(std::uint64_t count, std::size_t& p, Mesh& mesh) {
    constexpr std::size_t kRecord = 13;
    if (count == 0 || (bytes_.size() - p) / kRecord < count) return false;
    const char* const base = bytes_.data() + p;
    const std::uint64_t vertices = vertices_;
    const auto index = [](const char* q) {
      std::uint32_t u;
      std::memcpy(&u, q, 4);
      if (kBig != (std::endian::native == std::endian::big)) u = __builtin_bswap32(u);
      return u;
    };
    // Parts of consecutive faces, a fan-check count table each: a fixed number, whatever the
    // threads, and the same wedges in the same order as facesJoinAsGiven's.
    constexpr std::size_t kParts = 2;
    const auto range = [&](std::size_t part) {
      return std::pair<std::size_t, std::size_t>(count * part / kParts,
                                                 count * (part + 1) / kParts);
    };
    // The corners and offsets are built from the records (each written once) while the
    // records are checked; they are dropped where a check fails.
    tbb::task_group sizing;
    const bool vt = texcoords_, vn = normals_;
    sizing.run([&] {
      reserveOnHugePages(mesh.face_offsets, count + 1);
      assignGenerated(mesh.face_offsets, count + 1,
                      [](std::size_t i) { return static_cast<std::uint32_t>(3 * i); });
      reserveOnHugePages(mesh.corners, count * 3);
      assignGenerated(mesh.corners, count * 3, [&](std::size_t k) {
        const auto c = static_cast<std::int32_t>(index(base + k / 3 * kRecord + 1 + k % 3 * 4));
        return Corner{c, vt ? c : -1, vn ? c : -1};
      });
    });
    WedgeTable table(vertices, kParts);
    sizing.run([&] { table.reserve(3 * count); });  // the room mapped beside the counting
    std::atomic<bool> fine{true};
    tbb::parallel_for(std::size_t{0}, kParts, [&](std::size_t part) {
      const auto [first, last] = range(part);
      std::uint32_t* counts = table.counts(part);
      bool ok = true;
      for (std::size_t i = first; i < last; ++i) {
        const char* q = base + i * kRecord;
        const std::uint32_t a = index(q + 1), b = index(q + 5), c = index(q + 9);
        // An unsigned index past 2^31 - 1 is past any vertex count. A repeated corner goes the
        // slow way (the fan check would refuse it).
        const auto bad = [&](std::uint32_t u) {
          return kSigned ? static_cast<std::int32_t>(u) < 0 || u >= vertices : u >= vertices;
        };
        ok &= q[0] == 3 && !bad(a) && !bad(b) && !bad(c) && a != b && b != c && a != c;
        if (!ok) break;
        ++counts[a], ++counts[b], ++counts[c];
      }
      if (!ok) fine = false;
    });
    sizing.wait();
    if (!fine) {
      mesh.face_offsets.assign(1, 0);
      mesh.corners.clear();
      return false;
    }
    table.place();
    tbb::parallel_for(std::size_t{0}, kParts, [&](std::size_t part) {
      const auto [first, last] = range(part);
      for (std::size_t i = first; i < last; ++i) {
        const char* q = base + i * kRecord;
        const std::uint32_t v[3] = {index(q + 1), index(q + 5), index(q + 9)};
        table.add(part, v[0], v[2], v[1]);
        table.add(part, v[1], v[0], v[2]);
        table.add(part, v[2], v[1], v[0]);
      }
    });
    joined_ = table.fans();
    p += count * kRecord;
    return true;
  }

  template <bool kBig, bool kSigned>
  bool usualFaces(std::uint64_t count, std::size_t& p, Mesh& mesh) {
    const bool vt = texcoords_, vn = normals_;
    const char* const data = bytes_.data();
    const std::size_t size = bytes_.size();
    const std::uint64_t vertices = vertices_;
    mesh.face_offsets.resize(count + 1);  // [0] is 0
    std::uint32_t* offsets = mesh.face_offsets.data();
    std::size_t at = p;
    std::uint32_t corners = 0;
    for (std::uint64_t i = 0; i < count; ++i) {
      if (at >= size) return false;
      const auto n = static_cast<unsigned char>(data[at]);
      if (n < 3 || n > kMaxCorners || (size - at - 1) / 4 < n) return false;
      const char* q = data + at + 1;
      for (unsigned k = 0; k < n; ++k) {
        std::uint32_t u;
        std::memcpy(&u, q + 4 * k, 4);
        if (kBig != (std::endian::native == std::endian::big)) u = __builtin_bswap32(u);
        // An unsigned index past 2^31 - 1 is past any vertex count.
        if (kSigned ? static_cast<std::int32_t>(u) < 0 || u >= vertices : u >= vertices)
          return false;
        const auto c = static_cast<std::int32_t>(u);
        mesh.corners.push_back({c, vt ? c : -1, vn ? c : -1});
        indices_.push_back(u);
      }
      corners += n;
      at += 1 + 4 * std::size_t{n};
      offsets[i + 1] = corners;
    }
    p = at;
    return true;
  }

  // One record of |e| at |p| as the guard walks it: false where the guard would refuse it.
  // |indices| gets the vertex_indices list (count, first entry, entry type).
  template <typename Indices>
  bool record(const PlyElement& e, std::size_t& p, const Indices& indices) {
    for (const PlyProperty& q : e.properties) {
      if (!q.list) {
        if (bytes_.size() - p < q.type.size) return false;
        p += q.type.size;
        continue;
      }
      if (bytes_.size() - p < q.count_type.size) return false;
      const std::int64_t n = readInteger(bytes_.data() + p, q.count_type, big_);
      if (n < 0 ||
          static_cast<std::uint64_t>(n) > (bytes_.size() - p - q.count_type.size) / q.type.size)
        return false;
      p += q.count_type.size;
      if (q.role == Role::kIndices && !indices(n, bytes_.data() + p, q.type)) return false;
      p += static_cast<std::size_t>(n) * q.type.size;
    }
    return true;
  }

 private:
  std::string_view bytes_;
  bool big_;
  std::uint64_t vertices_;
  bool normals_ = false, texcoords_ = false;
  std::vector<std::uint32_t> indices_;  // the corners' vertices, for the fan check
  std::optional<bool> joined_;          // the fan check's answer, where faces() made it
  std::atomic<bool> ok_{true};
  tbb::task_group group_;
};

}  // namespace

std::string trailingBytesWarning(const std::string& label, std::size_t offset, std::size_t extra) {
  return label + ": byte " + std::to_string(offset) + ": " + std::to_string(extra) +
         " bytes follow the last element the header declares; they are ignored";
}

std::optional<Mesh> readBinaryPlyDirect(std::string_view bytes, const PlyHeader& h,
                                        const OpenMeshInput& input, const std::string& label,
                                        std::vector<std::string>& warnings) {
  if (!input.faces.value_or(0)) return std::nullopt;  // OpenMesh's "no faces", the old path's
  prefault(bytes.substr(h.body));
  Mesh mesh;  // before the reader, whose vertex task fills it, so that it outlives the task
  DirectReader reader(bytes, h, input);
  std::size_t p = h.body;
  const auto none = [](std::int64_t, const char*, const ScalarType&) { return true; };
  for (const PlyElement& e : h.elements) {
    const bool lists = e.hasLists();
    const std::uint64_t record = e.fixedBytes();
    // The guard's own check, at the same place: it throws what the guard would.
    checkElementCount(e.count, record, bytes.size() - p, e.name + " elements",
                      label + ": byte " + std::to_string(p));
    if (e.name == "vertex") {
      if (!reader.vertices(e, p, mesh)) return std::nullopt;
    } else if (e.name == "face") {
      if (!reader.faces(e, p, mesh)) return std::nullopt;
    } else if (!lists) {  // fixed-size records nobody reads
      p += static_cast<std::size_t>(e.count * record);
    } else {
      for (std::uint64_t i = 0; i < e.count; ++i)
        if (!reader.record(e, p, none)) return std::nullopt;
    }
  }
  if (!reader.facesJoin(mesh) || !reader.finish()) return std::nullopt;
  if (p != bytes.size()) warnings.push_back(trailingBytesWarning(label, p, bytes.size() - p));
  return mesh;
}

}  // namespace fcd
