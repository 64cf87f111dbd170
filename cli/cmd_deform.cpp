// fcdeform deform ANIM.json MESH -o OUT_DIR
#include <filesystem>

#include "commands.h"
#include "core/diagnostics.h"
#include "job/deform_job.h"
#include "job/frame_spec.h"

namespace fcd::cli {

namespace {

struct DeformArgs {
  DeformOptions options;
  std::string frames;
  std::string normals = "analytic";
};

}  // namespace

void setupDeform(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<DeformArgs>();
  DeformOptions& o = args->options;
  CLI::App* cmd = app.add_subcommand("deform", "Write the deformed mesh at every frame");
  cmd->add_option("animation", o.animation_path, "Animation description (JSON)")->required();
  cmd->add_option("mesh", o.mesh_path, "Rest mesh (see `fcdeform formats`)")->required();
  cmd->add_option("-o,--output", o.out_dir, "Output folder (must exist)")->required();
  cmd->add_option("--frames", args->frames, "Frames to write: N, A-B or A-BxK (every K-th)");
  cmd->add_option("--normals", args->normals,
                  "analytic: transform the input's normals by the deformation (default); "
                  "recompute: from the deformed faces; none: write no normals")
      ->check(CLI::IsMember({"analytic", "recompute", "none"}));
  cmd->add_option("--precision", o.write.precision, "Digits after the decimal point in text formats")
      ->default_val(6)
      ->check(CLI::Range(0, 17));
  cmd->add_flag("--ascii", o.write.ascii, "PLY: write ASCII instead of binary little-endian");
  cmd->add_option("--draco-bits", o.write.draco_bits,
                  "Draco: position quantisation bits, 0 for none (default 14)")
      ->default_val(14)
      ->check(CLI::Range(0, 30));
  cmd->add_option("--draco-speed", o.write.draco_speed, "Draco: 0 (smallest file) to 10 (fastest)")
      ->default_val(5)
      ->check(CLI::Range(0, 10));
  cmd->add_option("--name", o.name_pattern,
                  "Output file name pattern: {stem}, {frame}, {frame:04}, {ext} "
                  "(default {stem}.{frame:04}.{ext})");
  cmd->add_option("--format", o.format, "Output format (default: the --name extension, else obj)");
  cmd->add_option("--input-format", o.input_format, "Mesh format (default: from its extension)");
  cmd->add_flag("--overwrite", o.overwrite, "Replace existing output files");
  cmd->callback([&ctx, args] {
    ctx.action = [&ctx, args] {
      DeformOptions opts = args->options;
      if (!args->frames.empty()) opts.frames = parseFrameSpec(args->frames);
      opts.normals = args->normals == "recompute" ? NormalsMode::Recompute
                     : args->normals == "none"    ? NormalsMode::None
                                                  : NormalsMode::Analytic;
      Diagnostics diag([&ctx](const std::string& m) { printWarning(ctx, m); });
      const DeformResult r = runDeform(opts, ctx.formats, diag);
      if (!ctx.quiet) {
        ctx.out << "wrote " << r.frames << " frame" << (r.frames == 1 ? "" : "s") << " of "
                << r.vertices << " vertices to " << opts.out_dir;
        if (!r.files.empty()) {
          ctx.out << ": " << std::filesystem::path(r.files.front()).filename().string();
          if (r.files.size() > 1)
            ctx.out << " .. " << std::filesystem::path(r.files.back()).filename().string();
        }
        ctx.out << "\n";
      }
      return 0;
    };
  });
}

}  // namespace fcd::cli
