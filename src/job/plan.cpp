#include "job/plan.h"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "anim/frame_spec.h"
#include "anim/motion_warnings.h"
#include "core/checksum.h"
#include "core/error.h"
#include "core/file_read.h"
#include "core/version.h"
#include "fsys/path.h"
#include "io/mesh_encoding.h"
#include "io/mesh_input.h"
#include "io/mesh_limits.h"
#include "job/output_checks.h"
#include "job/output_names.h"

namespace fcd {

namespace fs = std::filesystem;

namespace {

const FormatDescriptor& outputFormat(const DeformOptions& o, const FormatRegistry& registry) {
  const FormatDescriptor* f = nullptr;
  const std::string ext = extensionOf(o.name_pattern);
  if (!o.format.empty()) {
    f = registry.find(o.format);
    if (!f)
      fail(ErrorKind::Usage, "--format " + o.format, "unknown format (see `fcdeform formats`)");
  } else if (!ext.empty() && ext != "{ext}") {  // "{ext}": the format's own, as by default
    f = registry.byExtension(ext);
    if (!f)
      fail(ErrorKind::Usage, "--name " + o.name_pattern,
           "no writer for '." + ext + "' (see `fcdeform formats`)");
  } else {
    f = registry.byName("obj");
  }
  if (!f->canWrite())
    fail(ErrorKind::Usage, f->name, "fcdeform cannot write " + f->name + " files");
  return *f;
}

// Every option of the output format, from the run's values. A given option that the format
// does not read is a Usage error naming the formats that do: the user meant something else.
FormatOptions resolveFormatOptions(const DeformOptions& o, const FormatDescriptor& f,
                                   const FormatRegistry& registry) {
  for (const auto& [name, value] : o.format_options.values()) {
    const std::vector<std::string> users = registry.formatsWithOption(name);
    if (std::find(users.begin(), users.end(), f.name) != users.end()) continue;
    std::string list;
    for (const std::string& u : users) list += (list.empty() ? "" : ", ") + u;
    fail(ErrorKind::Usage, "--" + name,
         "applies to " + (list.empty() ? "no format" : list) + ", not " + f.name +
             " (drop it, or choose one of those with --format)");
  }
  return f.resolve(o.format_options);
}

// Says once what the chosen format cannot carry of this mesh.
void warnAboutLosses(const Mesh& mesh, const FormatDescriptor& f, NormalsMode normals,
                     Diagnostics& diag) {
  const std::string lead = f.name + " output: ";
  if (mesh.hasTexcoords() && !f.carries.texcoords)
    diag.warn(lead + "texture coordinates are not carried by this format");
  if (mesh.hasNormals() && normals != NormalsMode::None && !f.carries.corner_normals) {
    // Slots that differ only in their index (one normal per vertex, listed in face order)
    // lose nothing when written one per vertex.
    const bool per_corner = normalsDifferAtAVertex(mesh);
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

std::string normalsName(NormalsMode m) {
  return m == NormalsMode::Analytic    ? "analytic"
         : m == NormalsMode::Recompute ? "recompute"
                                       : "none";
}

void readRestMesh(const DeformOptions& o, const FormatRegistry& registry, Diagnostics& diag,
                  JobPlan& p, std::string& mesh_checksum) {
  // A file is mapped and summed for the job's identity, and the text of an OBJ is never
  // resident whole next to the mesh (loadMesh); standard input's bytes are already in memory.
  Mesh input;
  if (o.mesh_bytes) {
    const std::string label = o.mesh_path == "-" ? "<stdin>" : o.mesh_path;
    input = readMeshBytes(*o.mesh_bytes, inputFormatFor(o.mesh_path, o.input_format, registry),
                          label, registry, diag, {});
    mesh_checksum = checksumHex(*o.mesh_bytes);
  } else {
    input = loadMesh(o.mesh_path, o.input_format, registry, diag, &mesh_checksum);
  }
  p.rest = o.normals == NormalsMode::Recompute ? withVertexNormalSlots(std::move(input))
           : o.normals == NormalsMode::None    ? withoutNormals(std::move(input))
                                               : std::move(input);
  p.analytic = o.normals == NormalsMode::Analytic && p.rest.hasNormals();
}

// The frames of the job, in increasing order: the description's range, or --frames. A
// sequence file holds start + k * step, so its frames must be one range.
void chooseFrames(const DeformOptions& o, JobPlan& p) {
  if (!o.frames) {
    p.range = p.anim.frames;
    checkFrameCount(p.range);
    p.all_frames = framesOf(p.range);
  } else {
    p.all_frames = o.frames->frames;
    std::sort(p.all_frames.begin(), p.all_frames.end());
    p.all_frames.erase(
        std::unique(p.all_frames.begin(), p.all_frames.end(),
                    [](double a, double b) { return frameMillis(a) == frameMillis(b); }),
        p.all_frames.end());
    if (p.all_frames.empty()) fail(ErrorKind::DataInvalid, "frames", "the frame range is empty");
    if (p.all_frames.size() > static_cast<std::size_t>(kMaxFramesPerRun))
      fail(ErrorKind::DataInvalid, "frames",
           std::to_string(p.all_frames.size()) + " frames exceed the limit of " +
               std::to_string(kMaxFramesPerRun) + " per run");
    const std::optional<FrameRange> range = o.frames->asRange();
    if (p.sequence && !range)
      fail(ErrorKind::Usage, "--frames " + o.frames->spec,
           p.out->name +
               " holds evenly spaced frames (start + k * step): give one range A-B or A-BxK, or "
               "write a per-frame format for a list with gaps");
    // A per-frame format's frames need no range; this one spans them (for messages).
    p.range = range.value_or(FrameRange{p.all_frames.front(), p.all_frames.back(), 1});
    // Evenly spaced frames are the range's own, start + i * step, so that a sequence file's
    // header and its frames agree to the bit.
    if (range) p.all_frames = framesOf(*range);
  }
  p.frames = o.chunk ? chunkFrames(p.all_frames, *o.chunk) : p.all_frames;
  if (p.to_stdout && p.frames.size() != 1)
    fail(ErrorKind::Usage, "-o -", "standard output takes exactly one frame (use --frames N)");
  if (p.sequence && !p.out->isChunkable() && o.chunk && o.chunk->count > 1)
    fail(ErrorKind::Usage, "--chunk",
         p.out->name +
             " needs the whole sequence at once; chunk a point cache or a per-frame "
             "format instead");
}

void nameOutputs(const DeformOptions& o, const std::string& pattern, JobPlan& p) {
  if (p.to_stdout) return;
  // Decided by the whole job, not this chunk, so that chunks name frames as one run does.
  const bool decimals = anySubframe(p.all_frames);
  if (p.sequence) {
    p.names.push_back(expandNamePattern(pattern, p.stem, p.range.start, p.ext, decimals));
  } else {
    if (patternNamesFrame(pattern) && !p.frames.empty() && p.frames.front() < 0)
      fail(ErrorKind::Usage, "--frames",
           "frame " + frameText(p.frames.front()) +
               " would get a file name that does not sort before frame 0's; write frames from "
               "0 on (or a point cache, which may start anywhere)");
    for (double f : p.frames)
      p.names.push_back(expandNamePattern(pattern, p.stem, f, p.ext, decimals));
  }
  for (const std::string& name : p.names) checkNotReserved(name, pattern);
  if (o.manifest) {
    p.manifest_name = manifestNameFor(p.stem, p.out->name);
    for (const std::string& name : p.names)
      if (name == p.manifest_name)
        fail(ErrorKind::Usage, "--name " + pattern, "the frames would overwrite the manifest");
  }
}

// The manifest's identity of this job: what changes the bytes, nothing a chunk changes.
Manifest identityOf(const DeformOptions& o, const JobPlan& p, const std::string& pattern,
                    const std::string& anim_text, const std::string& mesh_checksum) {
  Manifest m;
  m.tool_version = kVersion;
  m.mesh_name = fs::path(o.mesh_path).filename().string();
  m.mesh_checksum = mesh_checksum;
  m.animation_name = fs::path(o.animation_path).filename().string();
  m.animation_checksum = checksumHex(anim_text);
  m.options = {{"format", p.out->name}, {"name", pattern}, {"normals", normalsName(o.normals)}};
  // Every option the format declares as changing its bytes, so none can be forgotten.
  for (const FormatOption& option : p.out->options)
    if (option.changes_bytes)
      m.options[identityKey(option.name)] = std::to_string(p.options.get(option.name));
  // A frame file's bytes do not depend on the range; a sequence file's do.
  if (p.sequence)
    m.options["frames"] =
        frameText(p.range.start) + "-" + frameText(p.range.end) + "x" + frameText(p.range.step);
  return m;
}

}  // namespace

JobPlan planJob(const DeformOptions& o, const FormatRegistry& registry, Diagnostics& diag) {
  JobPlan p;
  const std::string anim_text =
      o.animation_bytes ? *o.animation_bytes : readFile(o.animation_path, kMaxDescriptionBytes);
  p.anim = parseAnimation(anim_text, o.animation_bytes ? kStdinLabel : o.animation_path);
  p.out = &outputFormat(o, registry);
  p.options = resolveFormatOptions(o, *p.out, registry);
  p.sequence = p.out->isSequence();
  p.to_stdout = o.out_dir == "-";
  p.stem = stemOf(o.mesh_path);
  p.ext = p.out->extensions.front();
  const std::string pattern =
      o.name_pattern.empty() ? defaultNamePattern(p.sequence) : o.name_pattern;
  checkNamePattern(pattern);
  if (p.to_stdout) {
    if (!o.stdout_sink) fail(ErrorKind::Usage, "-o -", "no standard output to write to");
    if (p.sequence)
      fail(ErrorKind::Usage, "-o -", p.out->name + " is a sequence file; write it to a folder");
  } else {
    p.dir = std::make_unique<Dir>(o.out_dir);  // before the mesh is read: fail fast
  }
  if (p.sequence && p.out->isChunkable() && !o.manifest)
    fail(ErrorKind::Usage, "--no-manifest",
         p.out->name + " output keeps its progress in the manifest; it cannot be turned off");
  std::string mesh_checksum;
  readRestMesh(o, registry, diag, p, mesh_checksum);
  chooseFrames(o, p);
  nameOutputs(o, pattern, p);
  p.identity = identityOf(o, p, pattern, anim_text, mesh_checksum);
  std::vector<std::string> inputs;
  if (!o.animation_bytes) inputs.push_back(o.animation_path);
  if (o.mesh_path != "-") inputs.push_back(o.mesh_path);
  if (p.dir) checkOutputNames(*p.dir, p.names, inputs);
  warnAboutLosses(p.rest, *p.out, o.normals, diag);
  // The description's own range, not --frames: a run of a few frames is no mistake in the file.
  warnAboutMotion(p.anim, p.anim.frames.start, p.anim.frames.end, diag);
  return p;
}

}  // namespace fcd
