// Mesh formats as descriptors in one explicit registry (see builtin_formats.cpp).
//
// Readers take the file's bytes wherever they are (a mapped file, a string), so stdin, tests and
// fuzzers need no disk. Writers come in two kinds behind one interface: per-frame formats
// encode one frame into a ByteSink, which the job streams to its own file; whole-sequence formats
// (point caches, glTF) receive every frame of the sequence and write one file. Whole frames cross
// the interface, never single vertices.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostics.h"
#include "core/frame_number.h"
#include "core/vec.h"
#include "io/byte_sink.h"
#include "io/format_option.h"
#include "mesh/mesh.h"

namespace fcd {

// One deformed frame: positions per vertex and normals per normal slot of the rest mesh.
struct FrameView {
  double frame = 0;    // may be a subframe (1.25)
  double seconds = 0;  // frame / fps
  std::span<const Vec3> positions;
  std::span<const Vec3> normals;
};

// The whole sequence a run belongs to, fixed by the full frame range (so that chunks of one
// job agree on it).
// Frame k is start + k * step (core/frame_number.h); the step may be a fraction of a frame.
struct SequenceInfo {
  SequenceInfo() = default;
  SequenceInfo(double first, double last, double every, double rate)
      : start(first), end(last), step(every), fps(rate) {}

  double start = 1, end = 1, step = 1;
  double fps = 24;
  std::size_t frameCount() const { return frameCountOf(start, end, step); }
  double frameAt(std::size_t k) const { return fcd::frameAt(start, step, k); }
  std::size_t indexOf(double frame) const {
    return static_cast<std::size_t>(std::llround((frame - start) / step));
  }
};

// Encoders and writers are made for one rest mesh, which outlives them, and one set of
// options; what they derive from the rest mesh they derive when they are made.
class FrameEncoder {
 public:
  virtual ~FrameEncoder() = default;
  // Puts the encoded file for |frame| into |out|. One encoder serves every frame of a run and
  // may encode several at once, from different threads.
  virtual void encode(const FrameView& frame, ByteSink& out) const = 0;
};

// The encoded file for |frame| as one string.
std::string encodeFrame(const FrameEncoder& encoder, const FrameView& frame);

// A whole-sequence format that needs every frame before it can write its file (glTF).
class SequenceWriter {
 public:
  virtual ~SequenceWriter() = default;
  // Checks that the sequence fits the format (throws fcd::Error naming |label|) and prepares.
  virtual void begin(const SequenceInfo& info, const std::string& label) = 0;
  // Frames arrive in increasing order.
  virtual void writeFrame(const FrameView& frame) = 0;
  // Puts the whole file into |out|, in pieces: the job's sink may stop it (a signal).
  virtual void finish(ByteSink& out) = 0;
};

// A sequence format whose frames each have a fixed place in the file (point caches), so that
// the frames, or chunks of frames, of one sequence can be written in any order and by several
// processes into one file. The job owns the file; this says what goes where.
class FixedFrameEncoder {
 public:
  virtual ~FixedFrameEncoder() = default;
  // The bytes before the first frame.
  virtual std::string header(const SequenceInfo& info) const = 0;
  // Each frame's size; frame k lies at header + k * frameBytes.
  virtual std::size_t frameBytes() const = 0;
  // The bytes of |frame| into |out| (resized). May run on several threads at once.
  virtual void encode(const FrameView& frame, std::string& out) const = 0;
  // Bytes a point when a frame's bytes are its points' in order, each point's of its position
  // alone (point caches); 0 otherwise. Then encodeRun writes |positions|, the points of a run
  // of the frame, at |out|: the bytes encode() puts at the run's place in the frame.
  virtual std::size_t runBytesPerPoint() const { return 0; }
  virtual void encodeRun(std::span<const Vec3> /*positions*/, char* /*out*/) const {}
};

// The factory of an encoder or writer class made from the rest mesh and the options, for a
// descriptor: `f.frame_encoder = encoderFor<ObjEncoder>;`.
template <typename Encoder>
std::unique_ptr<Encoder> encoderFor(const Mesh& rest, const FormatOptions& options) {
  return std::make_unique<Encoder>(rest, options);
}

// What a format can carry of a mesh; used to warn once when something is lost.
struct FormatCarries {
  bool faces = true;
  bool texcoords = false;
  bool corner_normals = false;  // per face-corner normals (hard edges)
  bool vertex_normals = false;
  bool shared_vertices = true;
  bool groups = false;  // OBJ groups, objects, materials
  bool colors = false;
  // Each file keeps the mesh's `mtllib` lines, so the libraries they name go beside it.
  bool material_libraries = false;
};

// A sequence file read back: every frame's positions (point caches, for `compare`).
struct FrameSequence {
  std::size_t points = 0;
  std::vector<double> times;  // per frame, in seconds
  std::vector<std::vector<Vec3>> frames;
};

// What a reader may do with bytes that are a mapped file's (MappedFile in core/file_read.h);
// both empty for bytes in memory. |copy| puts a piece into a buffer of the reader's (pread),
// false when it cannot: on this kind of virtual machine each page of a mapping costs a fault
// the first time it is read, and the copy a fraction of that. |release| gives back the pages of
// a piece the reader is done with, so that a whole text need not stay resident beside the mesh.
struct MappedBytes {
  std::function<bool(std::string_view part, char* out)> copy;
  std::function<void(std::string_view part)> release;
};

struct FormatDescriptor {
  std::string name;                     // "obj", "ply", ...
  std::vector<std::string> extensions;  // lower case, without the dot
  std::string title;                    // as prose names it: "OBJ", "Draco"
  std::string summary;
  std::vector<FormatOption> options;  // what the writer reads from the command line
  FormatCarries carries;
  // Whether |bytes| carry this format's signature (io/signature.h), so that a file named for
  // another format is told what it looks like. A format without a signature of its own (OBJ)
  // sets |looks_like_is_a_guess|: its test is tried after every other format's.
  std::function<bool(std::string_view bytes)> looks_like;
  bool looks_like_is_a_guess = false;
  // Reader: |label| names the source in errors; |mapped| is set when |bytes| are a mapped
  // file's. Null when the format cannot be read.
  std::function<Mesh(std::string_view bytes, const std::string& label, Diagnostics&,
                     const MappedBytes& mapped)>
      reader;
  // Reader of a sequence file's frames (throws DataInvalid naming |label|). Null for
  // per-frame formats.
  std::function<FrameSequence(const std::string& bytes, const std::string& label)> read_sequence;
  // Exactly one of these is set for a writable format: a file per frame, one file for the
  // sequence written at the end, or one file for the sequence with a fixed place per frame
  // (which chunks of one job can fill together). They get every option of the format
  // (resolveOptions).
  std::function<std::unique_ptr<FrameEncoder>(const Mesh& rest, const FormatOptions&)>
      frame_encoder;
  std::function<std::unique_ptr<SequenceWriter>(const Mesh& rest, const FormatOptions&)>
      sequence_writer;
  std::function<std::unique_ptr<FixedFrameEncoder>(const Mesh& rest, const FormatOptions&)>
      fixed_frame_encoder;

  // Every option of this format: |given|'s values, else the defaults.
  FormatOptions resolve(const FormatOptions& given = {}) const {
    return resolveOptions(options, given);
  }
  Mesh read(std::string_view bytes, const std::string& label, Diagnostics& diag,
            const MappedBytes& mapped = {}) const {
    return reader(bytes, label, diag, mapped);
  }
  bool canRead() const { return static_cast<bool>(reader); }
  bool canWrite() const { return frame_encoder || sequence_writer || fixed_frame_encoder; }
  bool isSequence() const { return sequence_writer || fixed_frame_encoder; }
  bool isChunkable() const { return static_cast<bool>(fixed_frame_encoder); }
};

class FormatRegistry {
 public:
  void add(FormatDescriptor format);
  const FormatDescriptor* byName(const std::string& name) const;
  const FormatDescriptor* byExtension(const std::string& extension) const;
  // The format a user means by |name|: its name or one of its extensions, in any case
  // ("drc" and "DRACO" are draco). Null when none.
  const FormatDescriptor* find(const std::string& name) const;
  // Every option any format declares, once each, in registry order. Formats that share an
  // option ("precision") declare it alike (a test checks).
  std::vector<FormatOption> allOptions() const;
  // The formats that declare the option |name|.
  std::vector<std::string> formatsWithOption(const std::string& name) const;
  // The format whose signature |bytes| carry, or null when none is clear.
  const FormatDescriptor* recognise(std::string_view bytes) const;
  // The format for |path|'s extension, or null.
  const FormatDescriptor* forPath(const std::string& path) const;
  const std::vector<FormatDescriptor>& all() const { return formats_; }

 private:
  std::vector<FormatDescriptor> formats_;
};

// Every format fcdeform knows, in the order `fcdeform formats` lists them.
FormatRegistry builtinFormats();

}  // namespace fcd
