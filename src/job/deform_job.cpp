#include "job/deform_job.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <thread>

#include "core/checksum.h"
#include "core/error.h"
#include "core/file_read.h"
#include "core/version.h"
#include "deform/deformer.h"
#include "io/atomic_file.h"
#include "io/mesh_input.h"
#include "io/mesh_limits.h"
#include "job/frame_spec.h"
#include "job/manifest.h"
#include "job/output_checks.h"
#include "job/output_names.h"
#include "job/shared_sequence.h"

namespace fcd {

namespace fs = std::filesystem;

namespace {

const FormatDescriptor& outputFormat(const DeformOptions& o, const FormatRegistry& registry) {
  const FormatDescriptor* f = nullptr;
  if (!o.format.empty()) {
    f = registry.byName(o.format);
    if (!f)
      fail(ErrorKind::Usage, "--format " + o.format, "unknown format (see `fcdeform formats`)");
  } else if (!o.name_pattern.empty() && !extensionOf(o.name_pattern).empty()) {
    f = registry.byExtension(extensionOf(o.name_pattern));
    if (!f)
      fail(ErrorKind::Usage, "--name " + o.name_pattern,
           "no writer for '." + extensionOf(o.name_pattern) + "' (see `fcdeform formats`)");
  } else {
    f = registry.byName("obj");
  }
  if (!f->canWrite())
    fail(ErrorKind::Usage, f->name, "fcdeform cannot write " + f->name + " files");
  return *f;
}

// Says once what the chosen format cannot carry of this mesh.
void warnAboutLosses(const Mesh& mesh, const FormatDescriptor& f, NormalsMode normals,
                     Diagnostics& diag) {
  const std::string lead = f.name + " output: ";
  if (mesh.hasTexcoords() && !f.carries.texcoords)
    diag.warn(lead + "texture coordinates are not carried by this format");
  if (mesh.hasNormals() && normals != NormalsMode::None && !f.carries.corner_normals) {
    bool per_corner = mesh.normals.size() != mesh.positions.size();
    for (size_t k = 0; !per_corner && k < mesh.normal_vertex.size(); ++k)
      per_corner = mesh.normal_vertex[k] != static_cast<int32_t>(k);
    if (per_corner && f.carries.vertex_normals)
      diag.warn(lead + "face-corner normals are not carried; one normal per vertex is written");
    else if (!f.carries.vertex_normals)
      diag.warn(lead + "normals are not carried by this format");
  }
  if (!mesh.statements.empty() && !f.carries.groups)
    diag.warn(lead + "groups, objects and materials are not carried by this format");
  if (!mesh.colors.empty() && !f.carries.colors)
    diag.warn(lead + "vertex colours are not carried by this format");
  if (!f.carries.shared_vertices)
    diag.warn(lead + "vertices are not shared between faces in this format");
}

std::string stemOf(const std::string& path) {
  if (path == "-") return "stdin";
  const std::string name = fs::path(path).filename().string();
  const size_t dot = name.rfind('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

// A run killed with SIGKILL leaves its temporary behind; the next run over the same outputs
// removes those whose process is gone.
void removeStaleTemporaries(const std::vector<std::string>& paths) {
  for (const std::string& p : paths) {
    const std::string prefix = fs::path(temporaryPathFor(p)).filename().string();
    const std::string stem = prefix.substr(0, prefix.rfind('-') + 1);  // ".name.tmp-"
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(fs::path(p).parent_path(), ec)) {
      const std::string n = e.path().filename().string();
      if (n.compare(0, stem.size(), stem) != 0) continue;
      const long pid = std::strtol(n.c_str() + stem.size(), nullptr, 10);
      if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
        fs::remove(e.path(), ec);
    }
  }
}

bool completeOnDisk(const std::string& path, const ManifestEntry& e) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(path, ec))) return false;
  if (fs::file_size(path, ec) != e.bytes || ec) return false;
  return checksumHex(readFile(path)) == e.checksum;
}

void checkCancel(const DeformOptions& o) {
  if (o.cancel && o.cancel->load() != 0)
    fail(ErrorKind::Interrupted, "", "interrupted by signal " + std::to_string(o.cancel->load()));
}

std::string normalsName(NormalsMode m) {
  return m == NormalsMode::Analytic    ? "analytic"
         : m == NormalsMode::Recompute ? "recompute"
                                       : "none";
}

// One worker's buffers, reused from frame to frame.
struct FrameSlot {
  std::vector<Vec3> positions, normals;
  std::vector<Mat3> jacobians;
  std::string bytes;  // the frame for standard output
  std::uint64_t size = 0;
  std::string checksum;
  int frame = 0;
  double seconds = 0;
};

// Everything a run needs, read and checked before the first byte is written.
struct Job {
  std::string anim_text, mesh_checksum, mesh_label, stem;
  Animation anim;
  const FormatDescriptor* out = nullptr;
  bool to_stdout = false, sequence = false, analytic = false;
  std::string pattern;
  Mesh rest;
  FrameRange range;
  std::vector<int> all_frames, frames;  // the whole range; this run's part of it
  std::vector<std::string> paths;       // one per frame, or the one sequence file
  Manifest identity;                    // the job as the manifest records it
  std::string manifest_path;            // empty: no manifest
};

Job prepareJob(const DeformOptions& o, const FormatRegistry& registry, Diagnostics& diag) {
  Job j;
  j.anim_text = readFile(o.animation_path, 64ull << 20);
  j.anim = parseAnimation(j.anim_text, o.animation_path);
  j.out = &outputFormat(o, registry);
  j.sequence = j.out->isSequence();
  j.to_stdout = o.out_dir == "-";
  j.pattern = o.name_pattern.empty() ? defaultNamePattern(j.sequence) : o.name_pattern;
  checkNamePattern(j.pattern);
  const FormatDescriptor& in_format = inputFormatFor(o.mesh_path, o.input_format, registry);
  if (j.to_stdout) {
    if (!o.stdout_sink) fail(ErrorKind::Usage, "-o -", "no standard output to write to");
    if (j.sequence)
      fail(ErrorKind::Usage, "-o -", j.out->name + " is a sequence file; write it to a folder");
  } else {
    checkOutputFolder(o.out_dir);
  }
  j.mesh_label = o.mesh_path == "-" ? "<stdin>" : o.mesh_path;
  {
    // The file is held in memory only while a reader builds the mesh from it
    // (docs/robustness.md).
    std::string file;
    if (!o.mesh_bytes) file = readFile(o.mesh_path, memoryBudgetBytes() / 8);
    const std::string& bytes = o.mesh_bytes ? *o.mesh_bytes : file;
    Mesh input = in_format.read(bytes, j.mesh_label, diag);
    checkMesh(input, j.mesh_label);
    j.mesh_checksum = checksumHex(bytes);
    j.rest = o.normals == NormalsMode::Recompute ? withVertexNormalSlots(std::move(input))
             : o.normals == NormalsMode::None    ? withoutNormals(std::move(input))
                                                 : std::move(input);
  }
  j.analytic = o.normals == NormalsMode::Analytic && j.rest.hasNormals();

  j.range = o.frames.value_or(j.anim.frames);
  checkFrameCount(j.range);
  j.all_frames = framesOf(j.range);
  j.frames = o.chunk ? chunkFrames(j.all_frames, *o.chunk) : j.all_frames;
  if (j.to_stdout && j.frames.size() != 1)
    fail(ErrorKind::Usage, "-o -", "standard output takes exactly one frame (use --frames N)");
  if (j.sequence && !j.out->chunkable && o.chunk && o.chunk->count > 1)
    fail(ErrorKind::Usage, "--chunk",
         j.out->name +
             " needs the whole sequence at once; chunk a point cache or a per-frame "
             "format instead");
  j.stem = stemOf(o.mesh_path);
  const std::string ext = j.out->extensions.front();
  if (!j.to_stdout) {
    if (j.sequence)
      j.paths.push_back(
          (fs::path(o.out_dir) / expandNamePattern(j.pattern, j.stem, j.range.start, ext))
              .string());
    else
      for (int f : j.frames)
        j.paths.push_back(
            (fs::path(o.out_dir) / expandNamePattern(j.pattern, j.stem, f, ext)).string());
  }
  // Outputs stay in the folder, never on an input, never over what is not a file; whether an
  // existing frame may be replaced is decided with the manifest (completeFrames).
  std::vector<std::string> inputs{o.animation_path};
  if (o.mesh_path != "-") inputs.push_back(o.mesh_path);
  if (!j.to_stdout) checkOutputPaths(j.paths, o.out_dir, inputs, true);

  // The manifest's identity of this job: what changes the bytes, nothing a chunk changes.
  Manifest& m = j.identity;
  m.tool_version = kVersion;
  m.mesh_name = fs::path(o.mesh_path).filename().string();
  m.mesh_checksum = j.mesh_checksum;
  m.animation_name = fs::path(o.animation_path).filename().string();
  m.animation_checksum = checksumHex(j.anim_text);
  m.options = {{"format", j.out->name},
               {"name", j.pattern},
               {"normals", normalsName(o.normals)},
               {"precision", std::to_string(o.write.precision)},
               {"ascii", o.write.ascii ? "1" : "0"},
               {"draco_bits", std::to_string(o.write.draco_bits)},
               {"draco_speed", std::to_string(o.write.draco_speed)}};
  // A frame file's bytes do not depend on the range; a sequence file's do.
  if (j.sequence)
    m.options["frames"] = std::to_string(j.range.start) + "-" + std::to_string(j.range.end) + "x" +
                          std::to_string(j.range.step);
  if (j.sequence && j.out->chunkable && !o.manifest)
    fail(ErrorKind::Usage, "--no-manifest",
         j.out->name + " output keeps its progress in the manifest; it cannot be turned off");
  if (o.manifest && !j.to_stdout) j.manifest_path = manifestPathFor(o.out_dir, j.stem);
  warnAboutLosses(j.rest, *j.out, o.normals, diag);
  return j;
}

// Which frames are complete already (--resume, checked against the manifest), after refusing
// to clobber existing outputs unless told to.
std::vector<bool> completeFrames(const Job& j, const DeformOptions& o, Diagnostics& diag) {
  std::optional<Manifest> previous;
  if (!j.manifest_path.empty() && o.resume) {
    previous = readManifest(j.manifest_path);
    if (previous && !previous->sameJob(j.identity)) {
      diag.warn(j.manifest_path + ": made by a different job; nothing is resumed");
      previous.reset();
    }
  }
  std::vector<bool> done(j.frames.size(), false);
  std::error_code ec;
  if (j.sequence) {
    const bool exists = fs::exists(fs::symlink_status(j.paths[0], ec));
    bool whole = exists && previous;
    for (int f : j.all_frames) {
      const ManifestEntry* e = whole ? previous->find(f) : nullptr;
      whole = e && e->file == fs::path(j.paths[0]).filename().string();
    }
    if (exists && !whole && !o.overwrite && !o.resume)
      fail(ErrorKind::CannotCreate, j.paths[0], "output exists (use --overwrite or --resume)");
    if (whole) done.assign(done.size(), true);
    return done;
  }
  for (size_t i = 0; i < j.paths.size(); ++i) {
    const bool exists = fs::exists(fs::symlink_status(j.paths[i], ec));
    if (previous) {
      const ManifestEntry* e = previous->find(j.frames[i]);
      done[i] = e && e->file == fs::path(j.paths[i]).filename().string() &&
                completeOnDisk(j.paths[i], *e);
    }
    if (exists && !done[i] && !o.overwrite && !o.resume)
      fail(ErrorKind::CannotCreate, j.paths[i], "output exists (use --overwrite or --resume)");
  }
  return done;
}

}  // namespace

std::vector<int> chunkFrames(const std::vector<int>& frames, const Chunk& chunk) {
  if (chunk.count < 1 || chunk.index < 1 || chunk.index > chunk.count)
    fail(ErrorKind::Usage,
         "--chunk " + std::to_string(chunk.index) + "/" + std::to_string(chunk.count),
         "expected I/N with 1 <= I <= N");
  const size_t n = frames.size(), k = static_cast<size_t>(chunk.count);
  const size_t begin = n * static_cast<size_t>(chunk.index - 1) / k;
  const size_t end = n * static_cast<size_t>(chunk.index) / k;
  return {frames.begin() + static_cast<long>(begin), frames.begin() + static_cast<long>(end)};
}

DeformResult runDeform(const DeformOptions& o, const FormatRegistry& registry, Diagnostics& diag,
                       const FrameCallback& on_frame) {
  // Everything is checked before anything is written.
  const Job j = prepareJob(o, registry, diag);
  std::vector<bool> done = completeFrames(j, o, diag);
  removeStaleTemporaries(j.paths);

  SequenceInfo info(j.range.start, j.range.end, j.range.step, j.anim.fps);
  std::unique_ptr<SequenceWriter> sequence;
  std::optional<SharedSequence> shared;
  if (j.sequence && std::find(done.begin(), done.end(), false) != done.end()) {
    sequence = j.out->sequence_writer(o.write);
    if (j.out->chunkable) {
      shared.emplace(j.manifest_path, j.paths[0], j.identity, j.all_frames);
      info.shared_file = shared->partialPath();
      const std::vector<bool> in_file = shared->open(
          j.frames, o.overwrite && !o.resume, [&] { sequence->begin(j.rest, info, j.paths[0]); });
      for (size_t i = 0; i < done.size(); ++i) done[i] = o.resume && in_file[i];
    } else {
      sequence->begin(j.rest, info, j.paths[0]);
    }
  }

  DeformResult result;
  result.vertices = j.rest.positions.size();
  result.faces = j.rest.faceCount();
  result.frames = j.frames.size();
  std::vector<size_t> todo;  // indices into j.frames
  for (size_t i = 0; i < j.frames.size(); ++i) {
    if (!done[i]) {
      todo.push_back(i);
      continue;
    }
    ++result.skipped;
    if (on_frame) on_frame({j.frames[i], j.paths[j.sequence ? 0 : i], 0, 0, true, j.frames.size()});
  }

  // Frames run in parallel; a lone frame (or the table builds) splits its vertices instead.
  const size_t cores = o.threads > 0 ? static_cast<size_t>(o.threads)
                                     : std::max(1u, std::thread::hardware_concurrency());
  const size_t workers = std::max<size_t>(1, std::min(todo.size(), cores));
  const Deformer deformer(j.anim, j.rest.positions,
                          {.jacobians = j.analytic,
                           .threads = static_cast<int>(workers > 1 ? 1 : cores),
                           .table_threads = static_cast<int>(cores)},
                          diag);
  std::vector<FrameSlot> slots(workers);
  for (FrameSlot& s : slots) {
    s.positions.resize(j.rest.positions.size());
    s.normals.resize(j.rest.normals.size());
    s.jacobians.resize(j.analytic ? j.rest.positions.size() : 0);
  }
  const std::unique_ptr<FrameEncoder> encoder =
      j.sequence ? nullptr : j.out->frame_encoder(o.write);

  // Computes (and for per-frame formats encodes and writes) j.frames[todo[k]] in slot |s|.
  auto work = [&](FrameSlot& s, size_t k) {
    const auto t0 = std::chrono::steady_clock::now();
    const size_t i = todo[k];
    s.frame = j.frames[i];
    deformer.evaluate(s.frame, s.positions, s.jacobians);
    if (j.analytic)
      transformNormals(j.rest.normals, j.rest.normal_vertex, s.jacobians, s.normals);
    else if (o.normals == NormalsMode::Recompute)
      recomputeNormals(j.rest, s.positions, s.normals);
    checkFrameFinite(s.frame, s.positions, s.normals);
    const FrameView view{s.frame, s.frame / j.anim.fps, s.positions, s.normals};
    if (j.to_stdout) {
      s.bytes = encodeFrame(*encoder, j.rest, view);
      s.size = s.bytes.size();
    } else if (!j.sequence) {
      // Streamed to the file and its checksum in pieces that are still in the cache.
      AtomicFile file(j.paths[i]);
      Checksum sum;
      ByteSink sink([&](std::string_view piece) {
        file.write(piece);
        sum.update(piece);
      });
      encoder->encode(j.rest, view, sink);
      sink.flush();
      file.commit();
      s.size = sink.size();
      s.checksum = sum.hex();
    }
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  std::vector<ManifestEntry> written;
  try {
    for (size_t base = 0; base < todo.size(); base += workers) {
      checkCancel(o);
      const size_t n = std::min(workers, todo.size() - base);
      std::vector<std::exception_ptr> errors(n);
      std::vector<std::thread> threads;
      for (size_t k = 1; k < n; ++k)
        threads.emplace_back([&, k] {
          try {
            work(slots[k], base + k);
          } catch (...) {
            errors[k] = std::current_exception();
          }
        });
      try {
        work(slots[0], base);
      } catch (...) {
        errors[0] = std::current_exception();
      }
      for (std::thread& t : threads) t.join();
      for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);
      // In frame order: sequence frames, stdout, manifest entries, callbacks.
      for (size_t k = 0; k < n; ++k) {
        FrameSlot& s = slots[k];
        const size_t i = todo[base + k];
        const std::string& path = j.to_stdout ? "-" : j.paths[j.sequence ? 0 : i];
        if (sequence) {
          sequence->writeFrame({s.frame, s.frame / j.anim.fps, s.positions, s.normals});
          const std::string_view bytes = sequence->lastFrameBytes();
          written.push_back(
              {s.frame, fs::path(path).filename().string(), bytes.size(), checksumHex(bytes)});
        } else if (j.to_stdout) {
          o.stdout_sink->write(s.bytes.data(), static_cast<std::streamsize>(s.bytes.size()));
          o.stdout_sink->flush();
          if (!*o.stdout_sink) fail(ErrorKind::IoError, "<stdout>", "write failed");
        } else {
          written.push_back({s.frame, fs::path(path).filename().string(), s.size, s.checksum});
          result.files.push_back(path);
        }
        if (on_frame)
          on_frame({s.frame, path, sequence ? sequence->lastFrameBytes().size() : s.size, s.seconds,
                    false, j.frames.size()});
      }
    }
    if (sequence) sequence->finish();
  } catch (...) {
    // A whole-run point cache is removed; a shared one keeps what other chunks wrote.
    if (sequence) sequence->abort();
    if (shared) written.clear();  // not flushed: nothing of it may be vouched for
    if (!j.manifest_path.empty() && !written.empty() && !j.sequence) {
      Manifest partial = j.identity;
      partial.frames = written;
      try {
        mergeManifest(j.manifest_path, partial);  // complete frames stay, for --resume
      } catch (const Error&) {
      }
    }
    throw;
  }
  if (shared) {
    if (shared->close(written)) result.files.push_back(j.paths[0]);
  } else if (sequence) {
    result.files.push_back(j.paths[0]);
    if (!j.manifest_path.empty()) {
      const std::string bytes = readFile(j.paths[0]);
      Manifest m = j.identity;
      m.frames = {{j.range.start, fs::path(j.paths[0]).filename().string(), bytes.size(),
                   checksumHex(bytes)}};
      mergeManifest(j.manifest_path, m);
    }
  } else if (!j.manifest_path.empty()) {
    Manifest m = j.identity;
    m.frames = std::move(written);
    mergeManifest(j.manifest_path, m);
  }
  if (!j.manifest_path.empty()) result.manifest = j.manifest_path;
  return result;
}

}  // namespace fcd
