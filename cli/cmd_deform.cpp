// fcdeform deform ANIM.json MESH -o OUT_DIR
#include <chrono>
#include <cstdlib>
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
  bool no_manifest = false, dry_run = false;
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

// "frame 12", "frames 1-48x2", or "5 frames" when they are not one range.
std::string framesText(const std::vector<double>& frames) {
  FrameSelection s;
  s.frames = frames;
  const std::optional<FrameRange> r = s.asRange();
  if (!r) return std::to_string(frames.size()) + " frames";
  return (r->start == r->end ? "frame " : "frames ") + rangeText(*r);
}

std::string jsonFrames(const std::vector<double>& frames) {
  std::string out = "[";
  for (std::size_t i = 0; i < frames.size(); ++i) out += (i ? "," : "") + frameText(frames[i]);
  return out + "]";
}

// One line per file on stdout ("new out/a.0001.obj frame 1: not in the folder"), the frames
// a point cache would fill under it in runs of one action, a summary unless quiet; with
// --log-json a "planned" event per file and a "dry_run" event instead.
void printDryRun(Context& ctx, const DryRunResult& r, const std::string& out_dir) {
  std::map<std::string, std::size_t> by_action;
  std::size_t frames_to_write = 0, frames_whole = 0;
  const bool json = ctx.log->mode() == LogMode::Json;
  for (const PlannedOutput& p : r.outputs) {
    ++by_action[actionName(p.action)];
    if (json) {
      std::string e = "{\"event\":\"planned\",\"action\":\"" + std::string(actionName(p.action)) +
                      "\",\"file\":" + jsonQuote(p.file) + ",\"frames\":" + jsonFrames(p.frames) +
                      ",\"reason\":" + jsonQuote(p.reason);
      if (!p.fill.empty()) {
        e += ",\"fill\":[";
        for (std::size_t i = 0; i < p.fill.size(); ++i)
          e += std::string(i ? "," : "") + "{\"frame\":" + frameText(p.fill[i].frame) +
               ",\"action\":\"" + actionName(p.fill[i].action) + "\"}";
        e += "]";
      }
      ctx.log->event(e + "}");
    } else {
      ctx.out << actionName(p.action) << " " << p.file << " " << framesText(p.frames) << ": "
              << p.reason << "\n";
    }
    for (std::size_t i = 0; i < p.fill.size();) {
      std::size_t j = i;
      std::vector<double> run;
      while (j < p.fill.size() && p.fill[j].action == p.fill[i].action)
        run.push_back(p.fill[j++].frame);
      (p.fill[i].action == OutputAction::Skip ? frames_whole : frames_to_write) += run.size();
      if (!json) ctx.out << "  " << actionName(p.fill[i].action) << " " << framesText(run) << "\n";
      i = j;
    }
  }
  const std::size_t skip = by_action["skip"];
  const std::size_t write = r.outputs.size() - skip;
  if (json) {
    ctx.log->event("{\"event\":\"dry_run\",\"files\":" + std::to_string(r.outputs.size()) +
                   ",\"write\":" + std::to_string(write) + ",\"skip\":" + std::to_string(skip) +
                   ",\"frames\":" + std::to_string(r.frames) + "}");
    return;
  }
  if (ctx.log->mode() == LogMode::Quiet) return;
  std::ostringstream line;
  line << "dry run: would write " << write << " file" << (write == 1 ? "" : "s");
  std::string parts;
  for (const auto& [action, n] : by_action)
    if (action != "skip" && n)
      parts += (parts.empty() ? "" : ", ") + std::to_string(n) + " " + action;
  if (!parts.empty()) line << " (" << parts << ")";
  line << " and skip " << skip << " whole";
  if (frames_to_write + frames_whole)
    line << ", filling " << frames_to_write << " frame" << (frames_to_write == 1 ? "" : "s")
         << " and keeping " << frames_whole << " whole";
  line << " in " << out_dir << "; nothing was written";
  ctx.out << line.str() << "\n";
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
  cmd->add_option("--frames", args->frames,
                  "Frames to write: N, A-B, A-BxK (every K-th), or a list of them: 1-10x2,15 "
                  "(pc2, mdd and glb take one range); subframes too: 1-12x0.25, 1.5");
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
  cmd->add_flag("--durable", o.durable,
                "Flush the outputs to disk (a point cache or glb before it gets its name, frame "
                "files when the run ends), so that a finished job survives a power loss too "
                "(slower; any kill is safe without it)");
  cmd->add_flag("--no-manifest", args->no_manifest,
                "Do not write OUT_DIR/<stem>.<format>.manifest.json");
  cmd->add_flag("--dry-run", args->dry_run,
                "Check everything a run checks and print, a line per file, what it would write "
                "(new, replace, damaged, missing) or skip (skip); write nothing");
  cmd->add_option("--threads", o.threads, "Frames computed at once (default: one per core)")
      ->check(CLI::Range(0, 1024));
  cmd->callback([&ctx, args] {
    ctx.action = [&ctx, args] {
      DeformOptions opts = args->options;
      if (!args->frames.empty()) opts.frames = FrameSelection::parse(args->frames);
      if (!args->chunk.empty()) opts.chunk = parseChunk(args->chunk);
      opts.manifest = !args->no_manifest;
      if (const char* kernel = std::getenv("FCD_KERNEL")) {
        try {
          opts.kernel = parseKernelName(kernel);
        } catch (const Error& e) {
          throw Error(e.kind(), "FCD_KERNEL", e.what());
        }
      }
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
      if (args->dry_run) {
        const DryRunResult plan = planDeform(opts, ctx.formats, diag);
        writingStarts();
        printDryRun(ctx, plan, opts.out_dir);
        return 0;
      }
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
