// OBJ out: positions and normals change per frame; texture coordinates, faces and grouping
// statements are formatted once, in parallel blocks, and copied into every frame.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/frame_number.h"
#include "core/memory_pages.h"
#include "io/common_options.h"
#include "io/formats/obj/obj.h"
#include "io/number_format.h"

namespace fcd {

namespace {

class ObjEncoder final : public FrameEncoder {
 public:
  // The fixed text is formatted on a thread of its own while the job sets up the rest (the
  // key tables, the frames' buffers); the first frame waits for it.
  ObjEncoder(const Mesh& rest, const FormatOptions& o)
      : rest_(rest), precision_(o.get("precision")), formatter_([this] {
          try {
            formatFixedParts();
          } catch (...) {
            error_ = std::current_exception();
          }
        }) {}

  ~ObjEncoder() override { waitForFixedParts(); }

  ObjEncoder(const ObjEncoder&) = delete;
  ObjEncoder& operator=(const ObjEncoder&) = delete;

  void encode(const FrameView& frame, ByteSink& out) const override {
    waitForFixedParts();
    if (error_) std::rethrow_exception(error_);
    std::string first = "# fcdeform frame " + frameText(frame.frame) + "\n";
    out.append(first);
    out.append(head_);
    // The precision is fixed for the whole frame: the loops are compiled once for each.
    switch (precision_) {
#define FCD_OBJ_PRECISION(P) \
  case P:                    \
    return changingLines<P>(frame, out);
      FCD_OBJ_PRECISION(0)
      FCD_OBJ_PRECISION(1)
      FCD_OBJ_PRECISION(2)
      FCD_OBJ_PRECISION(3)
      FCD_OBJ_PRECISION(4)
      FCD_OBJ_PRECISION(5)
      FCD_OBJ_PRECISION(6)
      FCD_OBJ_PRECISION(7)
      FCD_OBJ_PRECISION(8)
#undef FCD_OBJ_PRECISION
      default:
        return changingLines<-1>(frame, out);
    }
  }

 private:
  // Positions (with colours), texture coordinates, normals, faces; kPrecision is the
  // precision, or -1 for precision_.
  template <int kPrecision>
  void changingLines(const FrameView& frame, ByteSink& out) const {
    const bool colors = !rest_.colors.empty();
    // The changing lines are written straight into the sink: one bounds check per line.
    const size_t line_max = 4 + 3 * (kFixedMax + 1) + (colors ? 3 * (kShortestMax + 1) : 0);
    for (size_t i = 0; i < frame.positions.size(); ++i) {
      char* p = out.reserve(line_max);
      *p++ = 'v';
      p = writeVec<kPrecision>(p, frame.positions[i]);
      if (colors) {
        const Vec3& c = rest_.colors[i];
        for (int a = 0; a < 3; ++a) *p++ = ' ', p = writeShortest(p, c[a]);
      }
      *p++ = '\n';
      out.commit(p);
    }
    appendBlocks(texcoords_, out);
    for (const Vec3& n : frame.normals) {
      char* p = out.reserve(line_max);
      *p++ = 'v';
      *p++ = 'n';
      p = writeVec<kPrecision>(p, n);
      *p++ = '\n';
      out.commit(p);
    }
    appendBlocks(faces_, out);
  }

  template <int kPrecision>
  char* writeVec(char* p, const Vec3& v) const {
    for (int a = 0; a < 3; ++a) {
      *p++ = ' ';
      if constexpr (kPrecision < 0)
        p = writeFixed(p, v[a], precision_);
      else
        p = writeFixed<kPrecision>(p, v[a]);
    }
    return p;
  }

  // Decimal digits of n (n >= 1).
  static size_t digits(size_t n) {
    size_t d = 1;
    for (; n >= 10; n /= 10) ++d;
    return d;
  }

  // Text formatted once, in blocks (one per task), side by side in one buffer on huge pages,
  // each at a place with room for the longest it can be: pages past a block's end are never
  // touched. Every frame appends the blocks in order.
  struct Block {
    char* data = nullptr;
    size_t size = 0;
  };

  static void appendBlocks(const std::vector<Block>& blocks, ByteSink& out) {
    for (const Block& b : blocks) out.append(std::string_view(b.data, b.size));
  }

  // The longest a face corner's text can be: " v/t/n" with the longest index of each array;
  // the parts a mesh without texture coordinates or normals never writes are not counted
  // (the tighter each block's room, the fewer pages between the blocks are cleared).
  size_t cornerMax() const {
    const size_t nv = rest_.positions.size(), nt = rest_.texcoords.size(),
                 nn = rest_.normals.size();
    return 1 + digits(std::max<size_t>(nv, 1)) + (nt > 0 || nn > 0 ? 1 : 0) +
           (nt > 0 ? digits(nt) : 0) + (nn > 0 ? 1 + digits(nn) : 0);
  }

  void formatFixedParts() {
    constexpr size_t kTexcoordsPerBlock = size_t{1} << 17, kFacesPerBlock = size_t{1} << 17;
    size_t s = 0;
    for (; s < rest_.statements.size() && rest_.statements[s].before_face == 0; ++s)
      head_ += rest_.statements[s].text + '\n';
    const size_t first_statement = s;

    const size_t nt = rest_.texcoords.size();
    texcoords_.resize((nt + kTexcoordsPerBlock - 1) / kTexcoordsPerBlock);
    const size_t faces = rest_.faceCount();
    // Statements out of face order (no reader makes them) are placed as one pass would: in
    // one block.
    const bool in_order = std::is_sorted(rest_.statements.begin(), rest_.statements.end(),
                                         [](const MeshStatement& a, const MeshStatement& b) {
                                           return a.before_face < b.before_face;
                                         });
    faces_.resize(faces == 0 || !in_order ? 1 : (faces + kFacesPerBlock - 1) / kFacesPerBlock);
    const size_t faces_per_block = in_order ? kFacesPerBlock : std::max<size_t>(faces, 1);
    const size_t corner_max = cornerMax();
    const size_t tasks = texcoords_.size() + faces_.size();
    // Each task's range: texture coordinates [begin, end), or faces [begin, end) with the
    // statements [s_begin, s_end) among them: those before its faces (a statement before face
    // f comes just before it), and, in the last block, those after every face.
    struct Task {
      size_t begin = 0, end = 0, s_begin = 0, s_end = 0, offset = 0;
    };
    std::vector<Task> plan(tasks);
    const auto& sts = rest_.statements;
    const auto after = [](const MeshStatement& st, size_t f) { return st.before_face < f; };
    size_t bytes = 0;
    for (size_t task = 0; task < tasks; ++task) {
      Task& t = plan[task];
      t.offset = bytes;
      if (task < texcoords_.size()) {
        t.begin = task * kTexcoordsPerBlock;
        t.end = std::min(nt, t.begin + kTexcoordsPerBlock);
        bytes += (t.end - t.begin) * static_cast<size_t>(5 + 2 * kShortestMax);
        continue;
      }
      const size_t block = task - texcoords_.size();
      t.begin = block * faces_per_block;
      t.end = std::min(faces, t.begin + faces_per_block);
      t.s_begin =
          std::max(first_statement,
                   static_cast<size_t>(std::lower_bound(sts.begin(), sts.end(), t.begin, after) -
                                       sts.begin()));
      t.s_end =
          block + 1 == faces_.size()
              ? sts.size()
              : std::max(t.s_begin,
                         static_cast<size_t>(
                             std::lower_bound(sts.begin(), sts.end(), t.end, after) - sts.begin()));
      for (size_t k = t.s_begin; k < t.s_end; ++k) bytes += sts[k].text.size() + 1;
      bytes += 2 * (t.end - t.begin) +
               corner_max * (rest_.face_offsets[t.end] - rest_.face_offsets[t.begin]);
    }
    fixed_ = allocateOnHugePages(bytes);
    // The blocks of texture coordinates, then those of faces, formatted on every core.
    tbb::parallel_for(size_t{0}, tasks, [&](size_t task) {
      const Task& t = plan[task];
      char* const base = fixed_.get() + t.offset;
      if (task < texcoords_.size()) {
        texcoords_[task] = {base,
                            static_cast<size_t>(formatTexcoords(base, t.begin, t.end) - base)};
        return;
      }
      Block& b = faces_[task - texcoords_.size()];
      b = {base, static_cast<size_t>(formatFaces(base, t.begin, t.end, t.s_begin, t.s_end) - base)};
    });
  }

  // The "vt" lines of texture coordinates [begin, end).
  char* formatTexcoords(char* p, size_t begin, size_t end) const {
    for (size_t i = begin; i < end; ++i) {
      const Vec2& t = rest_.texcoords[i];
      *p++ = 'v';
      *p++ = 't';
      *p++ = ' ';
      p = writeShortest(p, t.x);
      *p++ = ' ';
      p = writeShortest(p, t.y);
      *p++ = '\n';
    }
    return p;
  }

  // The "f" lines of faces [begin, end), with the statements [s_begin, s_end) among them, each
  // just before the face it precedes, written at |p|; returns their end.
  char* formatFaces(char* p, size_t begin, size_t end, size_t s_begin, size_t s_end) const {
    const auto& sts = rest_.statements;
    size_t k = s_begin;
    const auto statement = [&p](const MeshStatement& st) {
      std::memcpy(p, st.text.data(), st.text.size());
      p += st.text.size();
      *p++ = '\n';
    };
    for (size_t f = begin; f < end; ++f) {
      for (; k < s_end && sts[k].before_face <= f; ++k) statement(sts[k]);
      *p++ = 'f';
      for (uint32_t c = rest_.face_offsets[f]; c < rest_.face_offsets[f + 1]; ++c) {
        const Corner& corner = rest_.corners[c];
        *p++ = ' ';
        p = writeUint(p, static_cast<uint64_t>(corner.v) + 1);
        if (corner.vt >= 0 || corner.vn >= 0) *p++ = '/';
        if (corner.vt >= 0) p = writeUint(p, static_cast<uint64_t>(corner.vt) + 1);
        if (corner.vn >= 0) {
          *p++ = '/';
          p = writeUint(p, static_cast<uint64_t>(corner.vn) + 1);
        }
      }
      *p++ = '\n';
    }
    for (; k < s_end; ++k) statement(sts[k]);
    return p;
  }

  void waitForFixedParts() const {
    const std::lock_guard<std::mutex> lock(wait_);
    if (formatter_.joinable()) formatter_.join();
  }

  const Mesh& rest_;
  int precision_;
  mutable std::mutex wait_;
  std::exception_ptr error_;              // what formatting the fixed text threw
  std::string head_;                      // the statements before every face
  PageMemory fixed_;                      // the blocks' bytes
  std::vector<Block> texcoords_, faces_;  // the lines every frame repeats, in blocks
  mutable std::thread formatter_;         // last: starts once the rest is constructed
};

}  // namespace

FormatDescriptor objFormat() {
  FormatDescriptor f;
  f.name = "obj";
  f.extensions = {"obj"};
  f.title = "OBJ";
  f.looks_like = looksLikeObj;
  f.looks_like_is_a_guess = true;
  f.summary = "Wavefront OBJ, one file per frame (read: fcdeform, in parallel)";
  f.options = {precisionOption()};
  f.carries = {.faces = true,
               .texcoords = true,
               .corner_normals = true,
               .vertex_normals = true,
               .shared_vertices = true,
               .groups = true,
               .colors = true,
               .material_libraries = true};
  f.reader = readObj;
  f.frame_encoder = encoderFor<ObjEncoder>;
  return f;
}

}  // namespace fcd
