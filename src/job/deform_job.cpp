#include "job/deform_job.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <thread>

#include "core/error.h"
#include "core/file_read.h"
#include "core/version.h"
#include "deform/deformer.h"
#include "io/atomic_file.h"
#include "io/mesh_input.h"
#include "job/frame_spec.h"
#include "job/manifest.h"
#include "job/output_names.h"

namespace fcd {

namespace fs = std::filesystem;

namespace {

void checkOutputFolder(const std::string& dir) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (ec || !fs::exists(st))
    fail(ErrorKind::CannotCreate, dir, "output folder does not exist (create it first)");
  if (!fs::is_directory(st)) fail(ErrorKind::CannotCreate, dir, "output path is not a folder");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    fail(ErrorKind::CannotCreate, dir, "output folder is not writable");
}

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

bool samePath(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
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
  std::unique_ptr<FrameEncoder> encoder;
  std::string bytes;
  int frame = 0;
  double seconds = 0;
};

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
  const std::string anim_text = readFile(o.animation_path, 64ull << 20);
  const Animation anim = parseAnimation(anim_text, o.animation_path);
  const FormatDescriptor& out_format = outputFormat(o, registry);
  const bool to_stdout = o.out_dir == "-";
  const std::string pattern =
      o.name_pattern.empty() ? defaultNamePattern(out_format.isSequence()) : o.name_pattern;
  checkNamePattern(pattern);
  const FormatDescriptor& in_format = inputFormatFor(o.mesh_path, o.input_format, registry);
  if (to_stdout) {
    if (!o.stdout_sink) fail(ErrorKind::Usage, "-o -", "no standard output to write to");
    if (out_format.isSequence())
      fail(ErrorKind::Usage, "-o -", out_format.name + " is a sequence file; write it to a folder");
  } else {
    checkOutputFolder(o.out_dir);
  }
  const std::string mesh_label = o.mesh_path == "-" ? "<stdin>" : o.mesh_path;
  const std::string mesh_bytes = o.mesh_bytes ? *o.mesh_bytes : readFile(o.mesh_path);
  const Mesh input = in_format.read(mesh_bytes, mesh_label, diag);
  checkMesh(input, mesh_label);

  const FrameRange range = o.frames.value_or(anim.frames);
  std::vector<int> frames = framesOf(range);
  if (o.chunk) frames = chunkFrames(frames, *o.chunk);
  if (to_stdout && frames.size() != 1)
    fail(ErrorKind::Usage, "-o -", "standard output takes exactly one frame (use --frames N)");
  if (out_format.isSequence() && o.chunk && o.chunk->count > 1)
    fail(ErrorKind::Usage, "--chunk",
         out_format.name +
             " writes one file for the whole sequence; chunk a "
             "per-frame format instead");
  const std::string stem = stemOf(o.mesh_path);
  const std::string ext = out_format.extensions.front();

  // The manifest's identity of this job: what changes the bytes, nothing that a chunk changes.
  Manifest run;
  run.tool_version = kVersion;
  run.mesh_name = fs::path(o.mesh_path).filename().string();
  run.mesh_checksum = checksumHex(mesh_bytes);
  run.animation_name = fs::path(o.animation_path).filename().string();
  run.animation_checksum = checksumHex(anim_text);
  run.options = {{"format", out_format.name},
                 {"name", pattern},
                 {"normals", normalsName(o.normals)},
                 {"precision", std::to_string(o.write.precision)},
                 {"ascii", o.write.ascii ? "1" : "0"},
                 {"draco_bits", std::to_string(o.write.draco_bits)},
                 {"draco_speed", std::to_string(o.write.draco_speed)}};
  // A frame file's bytes do not depend on the range; a sequence file's do.
  if (out_format.isSequence())
    run.options["frames"] = std::to_string(range.start) + "-" + std::to_string(range.end) + "x" +
                            std::to_string(range.step);
  const bool use_manifest = o.manifest && !to_stdout;
  const std::string manifest_path = use_manifest ? manifestPathFor(o.out_dir, stem) : "";
  std::optional<Manifest> previous;
  if (use_manifest && o.resume) {
    previous = readManifest(manifest_path);
    if (previous && !previous->sameJob(run)) {
      diag.warn(manifest_path + ": made by a different job; nothing is resumed");
      previous.reset();
    }
  }

  // Output names; refuse to clobber, unless told to replace or resume.
  std::vector<std::string> paths;
  if (!to_stdout) {
    if (out_format.isSequence())
      paths.push_back(
          (fs::path(o.out_dir) / expandNamePattern(pattern, stem, range.start, ext)).string());
    else
      for (int f : frames)
        paths.push_back((fs::path(o.out_dir) / expandNamePattern(pattern, stem, f, ext)).string());
  }
  std::vector<bool> skip(paths.size(), false);
  for (size_t i = 0; i < paths.size(); ++i) {
    if (samePath(paths[i], mesh_label) || samePath(paths[i], o.animation_path))
      fail(ErrorKind::CannotCreate, paths[i], "output would overwrite an input file");
    if (i > 0 && paths[i] == paths[i - 1])
      fail(ErrorKind::Usage, "--name " + pattern,
           "the pattern gives every frame the same name (add {frame})");
    std::error_code ec;
    const bool exists = fs::exists(fs::symlink_status(paths[i], ec));
    if (previous) {
      const ManifestEntry* e = previous->find(out_format.isSequence() ? range.start : frames[i]);
      skip[i] =
          e && e->file == fs::path(paths[i]).filename().string() && completeOnDisk(paths[i], *e);
    }
    if (exists && !skip[i] && !o.overwrite && !o.resume)
      fail(ErrorKind::CannotCreate, paths[i], "output exists (use --overwrite or --resume)");
  }
  removeStaleTemporaries(paths);

  Mesh rest = o.normals == NormalsMode::Recompute ? withVertexNormalSlots(input)
              : o.normals == NormalsMode::None    ? withoutNormals(input)
                                                  : input;
  warnAboutLosses(rest, out_format, o.normals, diag);
  const bool analytic = o.normals == NormalsMode::Analytic && rest.hasNormals();
  const Deformer deformer(anim, rest.positions, {.jacobians = analytic}, diag);

  DeformResult result;
  result.vertices = rest.positions.size();
  result.faces = rest.faceCount();
  std::vector<size_t> todo;  // indices into frames
  for (size_t i = 0; i < frames.size(); ++i) {
    const bool skipped = out_format.isSequence() ? skip[0] : !to_stdout && skip[i];
    if (!skipped) {
      todo.push_back(i);
    } else {
      ++result.skipped;
      if (on_frame)
        on_frame({frames[i], paths[out_format.isSequence() ? 0 : i], 0, 0, true, frames.size()});
    }
  }
  const SequenceInfo info{range.start, range.end, range.step, anim.fps};
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const size_t workers = std::max<size_t>(
      1, std::min<size_t>(todo.size(), o.threads > 0 ? static_cast<size_t>(o.threads) : hw));
  std::vector<FrameSlot> slots(workers);
  for (FrameSlot& s : slots) {
    s.positions.resize(rest.positions.size());
    s.normals.resize(rest.normals.size());
    s.jacobians.resize(analytic ? rest.positions.size() : 0);
    if (!out_format.isSequence()) s.encoder = out_format.frame_encoder(o.write);
  }
  std::unique_ptr<SequenceWriter> sequence;
  if (out_format.isSequence() && !todo.empty()) {
    sequence = out_format.sequence_writer(o.write);
    sequence->begin(rest, info, paths.front());
  }

  // Computes (and for per-frame formats encodes and writes) frames[todo[j]] in slot |s|.
  auto work = [&](FrameSlot& s, size_t j) {
    const auto t0 = std::chrono::steady_clock::now();
    const size_t i = todo[j];
    s.frame = frames[i];
    deformer.evaluate(s.frame, s.positions, s.jacobians);
    if (analytic)
      transformNormals(rest.normals, rest.normal_vertex, s.jacobians, s.normals);
    else if (o.normals == NormalsMode::Recompute)
      recomputeNormals(rest, s.positions, s.normals);
    if (!sequence) {
      s.bytes.clear();
      s.encoder->encode(rest, {s.frame, s.frame / anim.fps, s.positions, s.normals}, s.bytes);
      if (!to_stdout) writeFileAtomic(paths[i], s.bytes);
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
        FrameWritten fw{s.frame,        to_stdout ? "-" : paths[sequence ? 0 : i],
                        s.bytes.size(), s.seconds,
                        false,          frames.size()};
        if (sequence) {
          sequence->writeFrame({s.frame, s.frame / anim.fps, s.positions, s.normals});
        } else if (to_stdout) {
          o.stdout_sink->write(s.bytes.data(), static_cast<std::streamsize>(s.bytes.size()));
          o.stdout_sink->flush();
          if (!*o.stdout_sink) fail(ErrorKind::IoError, "<stdout>", "write failed");
        } else {
          written.push_back({s.frame, fs::path(paths[i]).filename().string(), s.bytes.size(),
                             checksumHex(s.bytes)});
          result.files.push_back(paths[i]);
        }
        if (on_frame) on_frame(fw);
      }
    }
    if (sequence) {
      sequence->finish();
      const std::string bytes = readFile(paths.front());
      written.push_back({range.start, fs::path(paths.front()).filename().string(), bytes.size(),
                         checksumHex(bytes)});
      result.files.push_back(paths.front());
    }
  } catch (...) {
    if (sequence) sequence->abort();
    // Frames already complete stay recorded, so that --resume can trust them.
    if (use_manifest && !written.empty()) {
      run.frames = written;
      try {
        mergeManifest(manifest_path, run);
      } catch (const Error&) {
      }
    }
    throw;
  }
  if (use_manifest) {
    run.frames = std::move(written);
    mergeManifest(manifest_path, run);
    result.manifest = manifest_path;
  }
  result.frames = frames.size();
  return result;
}

}  // namespace fcd
