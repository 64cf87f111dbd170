// `fcdeform plot`: the key curves of every channel, the kind of figure the method's paper
// draws. One panel per channel, titled with its target ("Rz(w)"): the normalised coordinate
// from 0 to 1 across, the factor up in the channel's unit (degrees or radians, world units, or
// a scale factor) with the amplitude applied, one solid line per key coloured by its frame
// along one colour map (a colour bar instead of a legend line per key when there are many),
// the control polygon and control points drawn faintly (a point's area grows with its weight),
// and optionally the blended curves at chosen frames as dashed lines. A channel's time curve
// gets a panel of its own, against the frame. Every curve is sampled through
// FactorCurve::evaluate, timeFactor and keyBlendAt/sampleChannel, the code the deformation
// itself uses, so points-form curves appear as the curves they are, not as their control
// polygons. Layout (pure arithmetic and text measurement) is separate from drawing.
#pragma once

#include <string>
#include <vector>

#include "anim/animation.h"
#include "render/axes.h"
#include "render/canvas.h"

namespace fcd {

struct PlotOptions {
  std::vector<double> frames;  // blended curves drawn dashed at these frames
  int width = 0, height = 0;   // pixels; 0: kPlotPanelWidth x kPlotPanelHeight per panel
};

inline constexpr int kPlotPanelWidth = 480;
inline constexpr int kPlotPanelHeight = 320;
inline constexpr int kPlotColumns = 3;  // panels per row at most

enum class PanelKind {
  Keys,       // the key curves (and blends) of a channel, against its coordinate
  TimeCurve,  // a channel's time curve f(t), against the frame
  Offset,     // a channel's offset o(t) (version 2: its keys travel), against the frame
};

// More keys than this get a colour bar instead of one legend line each.
inline constexpr size_t kMaxListedKeys = 6;

enum class LegendStyle { List, ColorBar };

struct LegendEntry {
  enum Mark { Line, Dashed, Dot } mark = Line;
  Rgb color;
  std::string text;
  double y = 0;  // the entry's centre line
};

// A panel's legend, right of its plot area. |box| holds every mark and label it draws.
struct LegendLayout {
  LegendStyle style = LegendStyle::List;
  Rect box;
  std::vector<LegendEntry> entries;
  // ColorBar: the bar runs from keyColor(0) at its bottom (the first key's frame) to
  // keyColor(1) at its top (the last key's); labelled frames sit right of it.
  Rect bar;
  double frame_lo = 0, frame_hi = 1;
  std::vector<double> bar_labels;  // frames labelled beside the bar
  std::string caption;             // above the bar
  double barY(double frame) const {
    const double t = frame_hi > frame_lo ? (frame - frame_lo) / (frame_hi - frame_lo) : 0;
    return bar.y + bar.h - t * bar.h;
  }
};

// Where a panel draws, in pixels from the picture's top left.
struct PanelLayout {
  PanelKind kind = PanelKind::Keys;
  size_t channel = 0;                 // into Animation::channels
  Rect cell;                          // the share of the picture the panel owns
  double x = 0, y = 0, w = 0, h = 0;  // the plot area inside the axes
  Ticks s_ticks;                      // horizontal: the coordinate 0 to 1, or the frame
  Ticks f_ticks;                      // vertical: the factor in the channel's unit
  // Key curves and control values are drawn multiplied by this: the channel's amplitude, so
  // that they are in the unit the vertical axis names (the time curve has its own panel).
  double value_scale = 1;
  std::string title, note, h_label, v_label;  // as drawn (already shortened to fit)
  Rect title_box, note_box, v_label_box;
  LegendLayout legend;
  double xAt(double s) const { return x + (s - s_ticks.lo) / (s_ticks.hi - s_ticks.lo) * w; }
  double yAt(double f) const { return y + h - (f - f_ticks.lo) / (f_ticks.hi - f_ticks.lo) * h; }
};

struct PlotLayout {
  int width = 0, height = 0;
  // One Keys panel per channel in the description's order, each followed by a TimeCurve
  // panel when the channel has a time curve.
  std::vector<PanelLayout> panels;
};

// The panels' places, axis ranges, labels and legends: every label and legend lies inside
// its panel's cell. Throws fcd::Error: DataInvalid when |anim| has no channels, Usage when
// the size leaves no room for the panels.
PlotLayout layoutCurvePlot(const Animation& anim, const PlotOptions& options);

// The plot as a file of |format|. Throws as layoutCurvePlot, and IoError when cairo fails.
std::string renderCurvePlot(const Animation& anim, const PlotOptions& options,
                            PictureFormat format);

// A key's colour: |t| = 0 for the first key's frame to 1 for the last's (dark blue to orange).
Rgb keyColor(double t);

// The plot areas' background, which nothing else in the picture uses.
inline constexpr Rgb kPanelFill{0.95, 0.95, 0.96};

}  // namespace fcd
