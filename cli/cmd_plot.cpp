// fcdeform plot ANIM.json -o curves.svg|.png|.pdf [--frames 1,12,24] [--size WxH]
#include "anim/animation.h"
#include "commands.h"
#include "core/error.h"
#include "description_input.h"
#include "render/canvas.h"
#include "render/curve_plot.h"
#include "render/frame_list.h"

namespace fcd::cli {

namespace {

struct PlotArgs {
  std::string animation, output, frames, size;
  bool overwrite = false;
};

// Blended curves beyond this many stop being readable as separate lines.
constexpr size_t kMaxPlotFrames = 16;

}  // namespace

void setupPlot(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand("plot", "Draw every channel's key curves (SVG, PNG or PDF)");
  cmd->add_option("animation", args->animation, "Animation description (JSON); - reads stdin")
      ->required();
  cmd->add_option("-o,--output", args->output, "Picture file: .svg, .png or .pdf")->required();
  cmd->add_option("--frames", args->frames,
                  "Also draw the blended curves at these frames, dashed: 1,12,24 (items may be "
                  "ranges A-BxK)");
  cmd->add_option("--size", args->size,
                  "Picture size WIDTHxHEIGHT in pixels (default: 480x320 "
                  "per panel, up to 3 panels a row)");
  cmd->add_flag("--overwrite", args->overwrite, "Replace an existing picture");
  cmd->callback([&ctx, args] {
    ctx.action = [&ctx, args] {
      PlotOptions options;
      const PictureFormat format = pictureFormatFor(args->output);
      if (!args->frames.empty()) options.frames = parseFrameList(args->frames, kMaxPlotFrames);
      if (!args->size.empty()) parsePictureSize(args->size, options.width, options.height);
      const Animation anim = loadDescription(args->animation, ctx.in);
      const std::size_t channels = anim.allChannels().size();
      if (channels == 0)
        fail(ErrorKind::DataInvalid, args->animation == "-" ? kStdinLabel : args->animation,
             "the description has no channels to plot; add one to \"channels\"");
      checkPictureOutput(args->output, args->overwrite, {args->animation});
      writePicture(args->output, renderCurvePlot(anim, options, format));
      if (!ctx.quiet)
        ctx.out << "wrote " << args->output << ": " << channels << " channel"
                << (channels == 1 ? "" : "s") << "\n";
      return 0;
    };
  });
}

}  // namespace fcd::cli
