#include "job/deform_job.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "core/error.h"
#include "deform/deformer.h"
#include "io/atomic_file.h"
#include "io/mesh_input.h"
#include "job/frame_spec.h"
#include "job/output_checks.h"
#include "job/output_names.h"

namespace fcd {

namespace fs = std::filesystem;

namespace {

const FormatDescriptor& outputFormat(const DeformOptions& o, const FormatRegistry& registry) {
  const FormatDescriptor* f = nullptr;
  if (!o.format.empty()) {
    f = registry.byName(o.format);
    if (!f) fail(ErrorKind::Usage, "--format " + o.format, "unknown format (see `fcdeform formats`)");
  } else if (!o.name_pattern.empty() && !extensionOf(o.name_pattern).empty()) {
    f = registry.byExtension(extensionOf(o.name_pattern));
    if (!f)
      fail(ErrorKind::Usage, "--name " + o.name_pattern,
           "no writer for '." + extensionOf(o.name_pattern) + "' (see `fcdeform formats`)");
  } else {
    f = registry.byName("obj");
  }
  if (!f->canWrite()) fail(ErrorKind::Usage, f->name, "fcdeform cannot write " + f->name + " files");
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
  const std::string name = fs::path(path).filename().string();
  const size_t dot = name.rfind('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

bool samePath(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

}  // namespace

DeformResult runDeform(const DeformOptions& o, const FormatRegistry& registry, Diagnostics& diag,
                       const FrameCallback& on_frame) {
  // Everything is checked before anything is written.
  const Animation anim = loadAnimation(o.animation_path);
  const FormatDescriptor& out_format = outputFormat(o, registry);
  const std::string pattern =
      o.name_pattern.empty() ? defaultNamePattern(out_format.isSequence()) : o.name_pattern;
  checkNamePattern(pattern);
  (void)inputFormatFor(o.mesh_path, o.input_format, registry);
  checkOutputFolder(o.out_dir);
  const Mesh input = loadMesh(o.mesh_path, o.input_format, registry, diag);

  const FrameRange range = o.frames.value_or(anim.frames);
  checkFrameCount(range);
  const std::vector<int> frames = framesOf(range);
  const std::string stem = stemOf(o.mesh_path);
  const std::string ext = out_format.extensions.front();
  std::vector<std::string> paths;
  if (out_format.isSequence())
    paths.push_back((fs::path(o.out_dir) / expandNamePattern(pattern, stem, range.start, ext)).string());
  else
    for (int f : frames)
      paths.push_back((fs::path(o.out_dir) / expandNamePattern(pattern, stem, f, ext)).string());
  for (size_t i = 0; i < paths.size(); ++i) {
    if (samePath(paths[i], o.mesh_path) || samePath(paths[i], o.animation_path))
      fail(ErrorKind::CannotCreate, paths[i], "output would overwrite an input file");
    if (i > 0 && paths[i] == paths[i - 1])
      fail(ErrorKind::Usage, "--name " + pattern, "the pattern gives every frame the same name (add {frame})");
    std::error_code ec;
    if (!o.overwrite && fs::exists(fs::symlink_status(paths[i], ec)))
      fail(ErrorKind::CannotCreate, paths[i], "output exists (use --overwrite to replace it)");
  }
  checkOutputPaths(paths, o.out_dir, {o.mesh_path, o.animation_path}, o.overwrite);

  Mesh rest = o.normals == NormalsMode::Recompute ? withVertexNormalSlots(input)
              : o.normals == NormalsMode::None    ? withoutNormals(input)
                                                  : input;
  warnAboutLosses(rest, out_format, o.normals, diag);
  const bool analytic = o.normals == NormalsMode::Analytic && rest.hasNormals();
  const Deformer deformer(anim, rest.positions, {.jacobians = analytic}, diag);

  std::vector<Vec3> positions(rest.positions.size());
  std::vector<Mat3> jacobians(analytic ? rest.positions.size() : 0);
  std::vector<Vec3> normals(rest.normals.size());
  SequenceInfo info{range.start, range.end, range.step, anim.fps};

  std::unique_ptr<FrameEncoder> encoder;
  std::unique_ptr<SequenceWriter> sequence;
  if (out_format.isSequence()) {
    sequence = out_format.sequence_writer(o.write);
    sequence->begin(rest, info, paths.front());
  } else {
    encoder = out_format.frame_encoder(o.write);
  }
  DeformResult result;
  result.vertices = rest.positions.size();
  result.faces = rest.faceCount();
  std::string buffer;
  try {
    for (size_t i = 0; i < frames.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const int frame = frames[i];
      deformer.evaluate(frame, positions, jacobians);
      if (analytic)
        transformNormals(rest.normals, rest.normal_vertex, jacobians, normals);
      else if (o.normals == NormalsMode::Recompute)
        recomputeNormals(rest, positions, normals);
      checkFrameFinite(frame, positions, normals);
      const FrameView view{frame, frame / anim.fps, positions, normals};
      FrameWritten written{frame, paths[sequence ? 0 : i], 0, 0};
      if (sequence) {
        sequence->writeFrame(view);
      } else {
        buffer.clear();
        encoder->encode(rest, view, buffer);
        writeFileAtomic(paths[i], buffer);
        written.bytes = buffer.size();
        result.files.push_back(paths[i]);
      }
      written.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (on_frame) on_frame(written);
    }
    if (sequence) {
      sequence->finish();
      result.files.push_back(paths.front());
    }
  } catch (...) {
    if (sequence) sequence->abort();
    removeOutputs(result.files);  // a failed run leaves no partial sequence
    throw;
  }
  result.frames = frames.size();
  return result;
}

}  // namespace fcd
