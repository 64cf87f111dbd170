// `fcdeform plot`: the key curves of every channel, the kind of figure the method's paper
// draws. One panel per channel, titled with its target ("Rz(w)"): the normalised coordinate
// from 0 to 1 across, the factor up (degrees or radians, world units, or a scale factor), one
// solid line per key coloured from the first key to the last, the control polygon and control
// points drawn faintly (a point's area grows with its weight), and optionally the blended
// curves at chosen frames as dashed lines. Every curve is sampled through FactorCurve::evaluate
// and the blends through keyBlendAt/sampleChannel, the code the deformation itself uses, so
// points-form curves appear as the curves they are, not as their control polygons.
#pragma once

#include <string>
#include <vector>

#include "anim/animation.h"
#include "render/axes.h"
#include "render/canvas.h"

namespace fcd {

struct PlotOptions {
  std::vector<int> frames;    // blended curves drawn dashed at these frames
  int width = 0, height = 0;  // pixels; 0: kPlotPanelWidth x kPlotPanelHeight per panel
};

inline constexpr int kPlotPanelWidth = 480;
inline constexpr int kPlotPanelHeight = 320;
inline constexpr int kPlotColumns = 3;  // panels per row at most

// Where a channel's panel draws, in pixels from the picture's top left.
struct PanelLayout {
  double x = 0, y = 0, w = 0, h = 0;  // the plot area inside the axes
  Ticks s_ticks;                      // horizontal: the coordinate, 0 to 1
  Ticks f_ticks;                      // vertical: the factor
  double xAt(double s) const { return x + (s - s_ticks.lo) / (s_ticks.hi - s_ticks.lo) * w; }
  double yAt(double f) const { return y + h - (f - f_ticks.lo) / (f_ticks.hi - f_ticks.lo) * h; }
};

struct PlotLayout {
  int width = 0, height = 0;
  std::vector<PanelLayout> panels;  // one per channel, in the description's order
};

// The panels' places and axis ranges. Throws fcd::Error: DataInvalid when |anim| has no
// channels, Usage when the size leaves no room for the panels.
PlotLayout layoutCurvePlot(const Animation& anim, const PlotOptions& options);

// The plot as a file of |format|. Throws as layoutCurvePlot, and IoError when cairo fails.
std::string renderCurvePlot(const Animation& anim, const PlotOptions& options,
                            PictureFormat format);

// A key's colour: |t| = 0 for the first key's frame to 1 for the last's (dark blue to orange).
Rgb keyColor(double t);

// The plot areas' background, which nothing else in the picture uses.
inline constexpr Rgb kPanelFill{0.95, 0.95, 0.96};

}  // namespace fcd
