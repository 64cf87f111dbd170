// fcdeform preview ANIM.json MESH -o sheet.png [--frames 1,12,24,48] [--view ...] [--size WxH]
//                  [--show-domain] [--threads N]
#include "anim/animation.h"
#include "commands.h"
#include "core/diagnostics.h"
#include "description_input.h"
#include "io/mesh_input.h"
#include "render/canvas.h"
#include "render/frame_list.h"
#include "render/mesh_preview.h"

namespace fcd::cli {

namespace {

struct PreviewArgs {
  std::string animation, mesh, output, frames, size, view = "front", input_format;
  bool overwrite = false, show_domain = false;
  int threads = 0;
};

}  // namespace

void setupPreview(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<PreviewArgs>();
  CLI::App* cmd =
      app.add_subcommand("preview", "Draw the deformed mesh at a few frames side by side (PNG)");
  cmd->add_option("animation", args->animation, "Animation description (JSON); - reads stdin")
      ->required();
  cmd->add_option("mesh", args->mesh, "Rest mesh (see `fcdeform formats`)")->required();
  cmd->add_option("-o,--output", args->output, "Picture file: .png (or .svg, .pdf)")->required();
  cmd->add_option("--frames", args->frames,
                  "Frames to draw: 1,12,24,48 (items may be ranges A-BxK; default: 4 frames "
                  "spread over the description's range)");
  cmd->add_option("--view", args->view, "Camera: front (along -z), side (from +x), top, iso")
      ->check(CLI::IsMember({"front", "side", "top", "iso"}));
  cmd->add_option("--size", args->size,
                  "Picture size WIDTHxHEIGHT in pixels (default: 400x400 per frame)");
  cmd->add_option("--input-format", args->input_format,
                  "Mesh format (default: from its extension)");
  cmd->add_flag("--show-domain", args->show_domain,
                "Also draw the normalised domain: its box, its pivot and the axes u, v, w");
  cmd->add_option("--threads", args->threads,
                  "Cells drawn at once (default: one per core); the picture is the same")
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("--overwrite", args->overwrite, "Replace an existing picture");
  cmd->callback([&ctx, args] {
    ctx.action = [&ctx, args] {
      PreviewOptions options;
      const PictureFormat format = pictureFormatFor(args->output);
      if (!args->frames.empty()) options.frames = parseFrameList(args->frames, kMaxPreviewFrames);
      if (!args->size.empty()) parsePictureSize(args->size, options.width, options.height);
      options.view = *parseView(args->view);
      options.show_domain = args->show_domain;
      options.threads = args->threads;
      Diagnostics diag([&ctx](const std::string& m) { printWarning(ctx, m); });
      const Animation anim = loadDescription(args->animation, ctx.in);
      const Mesh mesh = loadMesh(args->mesh, args->input_format, ctx.formats, diag);
      checkPictureOutput(args->output, args->overwrite, {args->animation, args->mesh});
      writePicture(args->output, renderPreview(anim, mesh, options, format, diag));
      if (!ctx.quiet) ctx.out << "wrote " << args->output << "\n";
      return 0;
    };
  });
}

}  // namespace fcd::cli
