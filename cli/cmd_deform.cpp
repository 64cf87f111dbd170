// fcdeform deform ANIM.json MESH -o OUT_DIR
#include <chrono>
#include <filesystem>
#include <map>
#include <sstream>

#include "anim/animation.h"
#include "anim/frame_spec.h"
#include "commands.h"
#include "core/diagnostics.h"
#include "core/error.h"
#include "core/file_read.h"
#include "io/mesh_limits.h"
#include "job/deform_job.h"
#include "signals.h"

namespace fcd::cli {

namespace {

struct DeformArgs {
  DeformOptions options;
  std::string frames, chunk;
  std::string normals = "analytic";
  bool no_manifest = false;
  std::map<std::string, int> format_values;  // by option name, filled by CLI11
  std::map<std::string, CLI::Option*> format_flags;
};

// A flag for every option the formats declare (io/format_option.h), with the formats it
// applies to in its help.
void addFormatOptions(CLI::App& cmd, const FormatRegistry& formats, DeformArgs& args) {
  for (const FormatOption& option : formats.allOptions()) {
    std::string users;
    for (const std::string& f : formats.formatsWithOption(option.name))
      users += (users.empty() ? "" : ", ") + f;
    const std::string formats_list = " [" + users + "]";
    int& value = args.format_values[option.name];
    CLI::Option* flag;
    if (option.is_switch) {
      flag = cmd.add_flag("--" + option.name, value, option.help + formats_list);
    } else {
      flag = cmd.add_option("--" + option.name, value,
                            option.help + " (default " + std::to_string(option.default_value) +
                                ")" + formats_list)
                 ->check(CLI::Range(option.min, option.max));
    }
    args.format_flags[option.name] = flag;
  }
}

// The format options the command line gave; the rest keep the format's defaults.
FormatOptions givenFormatOptions(const DeformArgs& args) {
  FormatOptions given;
  for (const auto& [name, flag] : args.format_flags)
    if (flag->count() > 0) given.set(name, args.format_values.at(name));
  return given;
}

Chunk parseChunk(const std::string& s) {
  Chunk c;
  char slash = 0;
  std::istringstream in(s);
  if (!(in >> c.index >> slash >> c.count) || slash != '/' || !in.eof())
    fail(ErrorKind::Usage, "--chunk " + s, "expected I/N, e.g. 2/4");
  return c;
}

// "wrote 2 frames (46 complete already) of 2930 vertices to out: a.0003.obj, a.0005.obj".
std::string summaryLine(const DeformResult& r, const std::string& out_dir) {
  namespace fs = std::filesystem;
  const std::size_t wrote = r.frames - r.skipped;
  std::ostringstream line;
  line << "wrote " << wrote << " frame" << (wrote == 1 ? "" : "s");
  if (r.skipped) line << " (" << r.skipped << " complete already)";
  line << " of " << r.vertices << " vertices to " << out_dir;
  if (r.sequence) {
    if (!r.files.empty())
      line << ": " << fs::path(r.files.front()).filename().string();
    else if (wrote > 0)
      line << " (the file appears once every frame of the job is in)";
    return line.str();
  }
  constexpr std::size_t kRunsShown = 8;
  for (std::size_t k = 0; k < r.written.size() && k < kRunsShown; ++k) {
    const WrittenRun& run = r.written[k];
    line << (k == 0 ? ": " : ", ") << fs::path(run.first_file).filename().string();
    if (run.last != run.first) line << " .. " << fs::path(run.last_file).filename().string();
  }
  if (r.written.size() > kRunsShown)
    line << " and " << r.written.size() - kRunsShown << " more runs";
  return line.str();
}

}  // namespace

void setupDeform(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<DeformArgs>();
  DeformOptions& o = args->options;
  CLI::App* cmd = app.add_subcommand("deform", "Write the deformed mesh at every frame");
  cmd->add_option("animation", o.animation_path, "Animation description (JSON); - reads stdin")
      ->required();
  cmd->add_option("mesh", o.mesh_path, "Rest mesh (see `fcdeform formats`); - reads stdin")
      ->required();
  cmd->add_option("-o,--output", o.out_dir,
                  "Output folder (must exist); - writes the one frame of --frames N to stdout")
      ->required();
  cmd->add_option("--frames", args->frames, "Frames to write: N, A-B or A-BxK (every K-th)");
  cmd->add_option("--chunk", args->chunk,
                  "Write only the I-th of N contiguous, nearly equal pieces of the range (I/N)");
  cmd->add_option("--normals", args->normals,
                  "analytic: transform the input's normals by the deformation (default); "
                  "recompute: from the deformed faces; none: write no normals")
      ->check(CLI::IsMember({"analytic", "recompute", "none"}));
  addFormatOptions(*cmd, ctx.formats, *args);
  cmd->add_option("--name", o.name_pattern,
                  "Output file name pattern: {stem}, {frame}, {frame:04}, {ext} "
                  "(default {stem}.{frame:04}.{ext})");
  cmd->add_option("--format", o.format, "Output format (default: the --name extension, else obj)");
  cmd->add_option("--input-format", o.input_format,
                  "Mesh format (default: from its extension; needed for stdin)");
  cmd->add_flag("--overwrite", o.overwrite,
                "Replace existing outputs, or another job's output in the folder");
  cmd->add_flag("--resume", o.resume,
                "Write only the frames that are not whole (the manifest's records are checked "
                "against the files)");
  cmd->add_flag("--no-manifest", args->no_manifest,
                "Do not write OUT_DIR/<stem>.<format>.manifest.json");
  cmd->add_option("--threads", o.threads, "Frames computed at once (default: one per core)")
      ->check(CLI::Range(0, 1024));
  cmd->callback([&ctx, args] {
    ctx.action = [&ctx, args] {
      DeformOptions opts = args->options;
      if (!args->frames.empty()) opts.frames = parseFrameSpec(args->frames);
      if (!args->chunk.empty()) opts.chunk = parseChunk(args->chunk);
      opts.manifest = !args->no_manifest;
      opts.format_options = givenFormatOptions(*args);
      opts.normals = args->normals == "recompute" ? NormalsMode::Recompute
                     : args->normals == "none"    ? NormalsMode::None
                                                  : NormalsMode::Analytic;
      opts.cancel = installStopHandlers();
      exitAtOnceOnStop(ctx.log->errorLine("interrupted by signal 2", 130),
                       ctx.log->errorLine("interrupted by signal 15", 143));
      opts.before_writing = writingStarts;
      if (opts.animation_path == "-") {
        if (opts.mesh_path == "-")
          fail(ErrorKind::Usage, "-",
               "standard input can hold the description or the mesh, not both");
        opts.animation_bytes = readStream(ctx.in, kStdinLabel, kMaxDescriptionBytes);
      }
      if (opts.mesh_path == "-") {
        if (opts.input_format.empty())
          fail(ErrorKind::Usage, "-", "reading a mesh from stdin needs --input-format");
        opts.mesh_bytes = readStream(ctx.in, "<stdin>", meshFileLimitBytes());
      }
      if (opts.out_dir == "-") opts.stdout_sink = &ctx.out;
      Diagnostics diag([&ctx](const std::string& m) { printWarning(ctx, m); });
      size_t done = 0;
      const auto t0 = std::chrono::steady_clock::now();
      DeformResult r;
      try {
        r = runDeform(opts, ctx.formats, diag, [&](const FrameWritten& f) {
          ++done;
          ctx.log->frame(f.frame, f.path, f.bytes, f.seconds, f.skipped, done, f.total);
        });
      } catch (const Error& e) {
        writingStarts();
        if (e.kind() != ErrorKind::Interrupted) throw;
        const int sig = opts.cancel->load();
        ctx.log->error(e.what(), 128 + sig);
        return 128 + sig;
      }
      writingStarts();  // from here on, the log prints
      ctx.log->finished(
          r.frames, r.skipped,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      const bool summary =
          ctx.log->mode() == LogMode::Normal || ctx.log->mode() == LogMode::Verbose;
      if (summary && opts.out_dir != "-") ctx.out << summaryLine(r, opts.out_dir) << "\n";
      return 0;
    };
  });
}

}  // namespace fcd::cli
