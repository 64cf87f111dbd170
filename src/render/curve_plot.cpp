#include "render/curve_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "anim/key_blend.h"
#include "core/error.h"
#include "core/vec.h"

namespace fcd {

namespace {

constexpr int kSamples = 600;  // per curve across [0, 1], plus its breakpoints
constexpr double kMarginLeft = 70, kMarginRight = 118, kMarginTop = 44, kMarginBottom = 48;
constexpr Rgb kInk{0.15, 0.15, 0.17};
constexpr Rgb kGrid{1, 1, 1};
constexpr size_t kMaxLegendKeys = 8;

struct Polyline {
  std::vector<Vec2> points;
};

// Coordinates where a curve changes piece: a polyline through them keeps its corners.
void addBreakpoints(const FactorCurve& c, std::vector<double>& s) {
  for (const double k : c.knots()) {
    if (!c.isPointsForm()) {
      s.push_back(k);
    } else if (k >= c.knots().front() && k <= c.knots().back()) {
      s.push_back(c.atParameter(k).s);
    }
  }
}

std::vector<double> sampleCoordinates(const std::vector<const FactorCurve*>& curves) {
  std::vector<double> s;
  for (int i = 0; i <= kSamples; ++i) s.push_back(static_cast<double>(i) / kSamples);
  for (const FactorCurve* c : curves) addBreakpoints(*c, s);
  std::erase_if(s, [](double x) { return !(x >= 0 && x <= 1); });
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

Polyline keyPolyline(const FactorCurve& curve) {
  Polyline p;
  for (const double s : sampleCoordinates({&curve}))
    p.points.push_back({s, curve.evaluate(s).value});
  return p;
}

Polyline blendPolyline(const Channel& ch, const KeyBlend& blend) {
  Polyline p;
  const auto s_values = sampleCoordinates({&ch.keys[blend.k0].curve, &ch.keys[blend.k1].curve});
  for (const double s : s_values) p.points.push_back({s, sampleChannel(ch, blend, s).value});
  return p;
}

// The control points as (coordinate, value): Greville abscissae for the values form.
std::vector<Vec2> controlPoints(const FactorCurve& c) {
  std::vector<Vec2> out;
  const std::vector<double>& f = c.values();
  for (size_t i = 0; i < f.size(); ++i) {
    double s = 0;
    if (c.isPointsForm()) {
      s = c.abscissas()[i];
    } else if (c.degree() == 0) {
      s = 0.5 * (c.knots()[i] + c.knots()[i + 1]);
    } else {
      for (int j = 1; j <= c.degree(); ++j) s += c.knots()[i + j];
      s /= c.degree();
    }
    out.push_back({s, f[i]});
  }
  return out;
}

double neutralValue(const Target& t) {
  return t.op == Op::Scale ? 1.0 : 0.0;
}

// Where |frame| sits from the first key to the last (over the frame range for a single key),
// for its colour.
double keyPosition(const Animation& anim, const Channel& ch, double frame) {
  double a = ch.keys.front().frame, b = ch.keys.back().frame;
  if (!(b > a)) {
    a = anim.frames.start;
    b = anim.frames.end;
  }
  return b > a ? std::clamp((frame - a) / (b - a), 0.0, 1.0) : 0.0;
}

std::string frameLabel(double frame) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "frame %g", frame);
  return buf;
}

// Everything one panel draws, in data coordinates.
struct PanelData {
  std::vector<Polyline> keys;
  std::vector<std::vector<Vec2>> controls;
  std::vector<Polyline> blends;
  std::vector<Rgb> key_colors, blend_colors;
};

PanelData panelData(const Animation& anim, const Channel& ch, const std::vector<int>& frames) {
  PanelData d;
  for (const Key& k : ch.keys) {
    d.keys.push_back(keyPolyline(k.curve));
    d.controls.push_back(controlPoints(k.curve));
    d.key_colors.push_back(keyColor(keyPosition(anim, ch, k.frame)));
  }
  for (const int f : frames) {
    d.blends.push_back(blendPolyline(ch, keyBlendAt(ch, f, anim.frames)));
    d.blend_colors.push_back(keyColor(keyPosition(anim, ch, f)));
  }
  return d;
}

Ticks factorTicks(const Target& target, const PanelData& d) {
  double lo = neutralValue(target), hi = lo;
  const auto extend = [&](const Vec2& p) {
    if (!std::isfinite(p.y)) return;
    lo = std::min(lo, p.y);
    hi = std::max(hi, p.y);
  };
  for (const auto& line : d.keys) std::for_each(line.points.begin(), line.points.end(), extend);
  for (const auto& line : d.blends) std::for_each(line.points.begin(), line.points.end(), extend);
  for (const auto& cps : d.controls) std::for_each(cps.begin(), cps.end(), extend);
  lo = std::max(lo, -1e300);
  hi = std::min(hi, 1e300);
  const double pad = 0.05 * hi - 0.05 * lo;
  return niceTicks(lo - pad, hi + pad, 5);
}

std::string verticalLabel(const Animation& anim, const Target& t) {
  const std::string axis(1, "xyz"[t.axis]);
  switch (t.op) {
    case Op::Translate:
      return "translation along " + axis + " (world units)";
    case Op::Scale:
      return "scale along " + axis + " (factor)";
    case Op::Rotate:
      return "rotation about " + axis + (anim.radians ? " (radians)" : " (degrees)");
  }
  return "";
}

std::string horizontalLabel(const Target& t) {
  return std::string(1, "uvw"[t.coord]) + ": normalised " + "xyz"[t.coord] + " coordinate";
}

std::string panelTitle(const Channel& ch) {
  std::string title = ch.target.name();
  if (!ch.name.empty()) title += "  " + ch.name;
  return title;
}

std::string panelNote(const Channel& ch) {
  std::string note;
  if (ch.amplitude != 1.0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "keys \u00d7 amplitude %g", ch.amplitude);
    note = buf;
  }
  if (ch.time_curve) note += std::string(note.empty() ? "keys" : ",") + " \u00d7 time curve";
  if (ch.interpolation == Interpolation::Step)
    note += std::string(note.empty() ? "" : ", ") + "step";
  return note;
}

// |text| shortened with "..." to at most |width| pixels in the current font.
std::string fitText(cairo_t* cr, std::string text, double width) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  if (e.x_advance <= width) return text;
  while (!text.empty()) {
    // Drop one whole UTF-8 character: its continuation bytes, then its lead byte.
    while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80)
      text.pop_back();
    if (!text.empty()) text.pop_back();
    cairo_text_extents(cr, (text + "...").c_str(), &e);
    if (e.x_advance <= width) break;
  }
  return text + "...";
}

void linePath(cairo_t* cr, const PanelLayout& p, const std::vector<Vec2>& points) {
  for (size_t i = 0; i < points.size(); ++i) {
    const double x = p.xAt(points[i].x), y = p.yAt(points[i].y);
    if (i == 0)
      cairo_move_to(cr, x, y);
    else
      cairo_line_to(cr, x, y);
  }
}

void drawBackground(cairo_t* cr, const PanelLayout& p) {
  setColor(cr, kPanelFill);
  cairo_rectangle(cr, p.x, p.y, p.w, p.h);
  cairo_fill(cr);
  setColor(cr, kGrid);
  cairo_set_line_width(cr, 1);
  for (const double v : p.f_ticks.values) {
    cairo_move_to(cr, p.x, p.yAt(v));
    cairo_line_to(cr, p.x + p.w, p.yAt(v));
  }
  for (const double v : p.s_ticks.values) {
    cairo_move_to(cr, p.xAt(v), p.y);
    cairo_line_to(cr, p.xAt(v), p.y + p.h);
  }
  cairo_stroke(cr);
}

void drawControls(cairo_t* cr, const PanelLayout& p, const std::vector<Vec2>& cps,
                  const std::vector<double>& weights, Rgb color) {
  setColor(cr, color, 0.35);
  cairo_set_line_width(cr, 1);
  linePath(cr, p, cps);
  cairo_stroke(cr);
  double w_max = 1;
  for (const double w : weights) w_max = std::max(w_max, w);
  for (size_t i = 0; i < cps.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    const double r = std::clamp(3.0 * std::sqrt(w), 1.5, 9.0);  // area proportional to weight
    cairo_new_sub_path(cr);
    cairo_arc(cr, p.xAt(cps[i].x), p.yAt(cps[i].y), r, 0, 2 * std::numbers::pi);
  }
  setColor(cr, color, 0.45);
  cairo_fill(cr);
}

void drawCurves(cairo_t* cr, const PanelLayout& p, const Channel& ch, const PanelData& d,
                const std::vector<int>& frames) {
  cairo_save(cr);
  cairo_rectangle(cr, p.x, p.y, p.w, p.h);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (size_t k = 0; k < ch.keys.size(); ++k)
    drawControls(cr, p, d.controls[k], ch.keys[k].curve.weights(), d.key_colors[k]);
  cairo_set_line_width(cr, 2);
  for (size_t k = 0; k < ch.keys.size(); ++k) {
    setColor(cr, d.key_colors[k]);
    linePath(cr, p, d.keys[k].points);
    cairo_stroke(cr);
  }
  const double dash[] = {6, 4};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_line_width(cr, 2);
  for (size_t i = 0; i < frames.size(); ++i) {
    setColor(cr, d.blend_colors[i]);
    linePath(cr, p, d.blends[i].points);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

void drawAxes(cairo_t* cr, const Animation& anim, const PanelLayout& p, const Channel& ch) {
  setColor(cr, kInk);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, p.x, p.y, p.w, p.h);
  for (const double v : p.f_ticks.values) {
    cairo_move_to(cr, p.x - 5, p.yAt(v));
    cairo_line_to(cr, p.x, p.yAt(v));
  }
  for (const double v : p.s_ticks.values) {
    cairo_move_to(cr, p.xAt(v), p.y + p.h);
    cairo_line_to(cr, p.xAt(v), p.y + p.h + 5);
  }
  cairo_stroke(cr);
  useFont(cr, 11);
  for (const double v : p.f_ticks.values)
    drawText(cr, p.x - 8, p.yAt(v), tickLabel(v, p.f_ticks.step), 1, 0.5);
  for (const double v : p.s_ticks.values)
    drawText(cr, p.xAt(v), p.y + p.h + 8, tickLabel(v, p.s_ticks.step), 0.5, 0);
  useFont(cr, 12);
  drawText(cr, p.x + p.w / 2, p.y + p.h + 26, horizontalLabel(ch.target), 0.5, 0);
  cairo_save(cr);
  cairo_translate(cr, p.x - kMarginLeft + 8, p.y + p.h / 2);
  cairo_rotate(cr, -std::numbers::pi / 2);
  drawText(cr, 0, 0, verticalLabel(anim, ch.target), 0.5, 0);
  cairo_restore(cr);
  useFont(cr, 15, true);
  drawText(cr, p.x, p.y - 26, fitText(cr, panelTitle(ch), p.w + kMarginRight - 12), 0, 0.5);
  const std::string note = panelNote(ch);
  useFont(cr, 11);
  if (!note.empty()) drawText(cr, p.x + p.w, p.y - 8, note, 1, 1);
}

// Legend entries: every key when there are few, else the first and last few.
std::vector<size_t> legendKeys(size_t n) {
  std::vector<size_t> out;
  for (size_t i = 0; i < n; ++i)
    if (n <= kMaxLegendKeys || i < kMaxLegendKeys / 2 || i + kMaxLegendKeys / 2 > n - 1)
      out.push_back(i);
  return out;
}

void legendEntry(cairo_t* cr, double x, double y, Rgb color, bool dashed, const std::string& text) {
  setColor(cr, color);
  cairo_set_line_width(cr, 2);
  const double dash[] = {4, 3};
  cairo_set_dash(cr, dash, dashed ? 2 : 0, 0);
  cairo_move_to(cr, x, y);
  cairo_line_to(cr, x + 20, y);
  cairo_stroke(cr);
  cairo_set_dash(cr, dash, 0, 0);
  setColor(cr, kInk);
  drawText(cr, x + 26, y, text, 0, 0.5);
}

void drawLegend(cairo_t* cr, const PanelLayout& p, const Channel& ch, const PanelData& d,
                const std::vector<int>& frames) {
  useFont(cr, 11);
  const double x = p.x + p.w + 12;
  double y = p.y + 8;
  const std::vector<size_t> shown = legendKeys(ch.keys.size());
  for (size_t i = 0; i < shown.size(); ++i) {
    if (i > 0 && shown[i] != shown[i - 1] + 1) {
      drawText(cr, x + 26, y, "...", 0, 0.5);
      y += 16;
    }
    const Key& k = ch.keys[shown[i]];
    legendEntry(cr, x, y, d.key_colors[shown[i]], false, frameLabel(k.frame) + " key");
    y += 16;
  }
  for (size_t i = 0; i < frames.size() && y < p.y + p.h; ++i) {
    legendEntry(cr, x, y, d.blend_colors[i], true, frameLabel(frames[i]));
    y += 16;
  }
}

}  // namespace

Rgb keyColor(double t) {
  // Stops of matplotlib's "plasma" map from 0 to 0.85, which stays dark enough on white.
  static constexpr Rgb kStops[] = {{0.050, 0.030, 0.528},
                                   {0.417, 0.000, 0.658},
                                   {0.693, 0.165, 0.565},
                                   {0.881, 0.392, 0.383},
                                   {0.973, 0.580, 0.254}};
  constexpr int kLast = static_cast<int>(std::size(kStops)) - 1;
  t = std::clamp(t, 0.0, 1.0) * kLast;
  const int i = std::min(static_cast<int>(t), kLast - 1);
  const double u = t - i;
  const Rgb a = kStops[i], b = kStops[i + 1];
  return {a.r + u * (b.r - a.r), a.g + u * (b.g - a.g), a.b + u * (b.b - a.b)};
}

PlotLayout layoutCurvePlot(const Animation& anim, const PlotOptions& options) {
  const int n = static_cast<int>(anim.channels.size());
  if (n == 0) fail(ErrorKind::DataInvalid, "", "the description has no channels to plot");
  const int cols = std::min(n, kPlotColumns), rows = (n + cols - 1) / cols;
  PlotLayout layout;
  layout.width = options.width > 0 ? options.width : cols * kPlotPanelWidth;
  layout.height = options.height > 0 ? options.height : rows * kPlotPanelHeight;
  const double cell_w = static_cast<double>(layout.width) / cols;
  const double cell_h = static_cast<double>(layout.height) / rows;
  const double w = std::floor(cell_w - kMarginLeft - kMarginRight);
  const double h = std::floor(cell_h - kMarginTop - kMarginBottom);
  if (w < 40 || h < 40)
    fail(ErrorKind::Usage, "--size",
         "too small for " + std::to_string(n) + " panels (at least " + std::to_string(cols * 230) +
             "x" + std::to_string(rows * 135) + ")");
  for (int i = 0; i < n; ++i) {
    PanelLayout p;
    p.x = std::floor((i % cols) * cell_w + kMarginLeft);
    p.y = std::floor((i / cols) * cell_h + kMarginTop);
    p.w = w;
    p.h = h;
    p.s_ticks = niceTicks(0, 1, 5);
    p.f_ticks =
        factorTicks(anim.channels[i].target, panelData(anim, anim.channels[i], options.frames));
    layout.panels.push_back(p);
  }
  return layout;
}

std::string renderCurvePlot(const Animation& anim, const PlotOptions& options,
                            PictureFormat format) {
  const PlotLayout layout = layoutCurvePlot(anim, options);
  return renderPicture(format, layout.width, layout.height, [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    for (size_t i = 0; i < anim.channels.size(); ++i) {
      const Channel& ch = anim.channels[i];
      const PanelLayout& p = layout.panels[i];
      const PanelData d = panelData(anim, ch, options.frames);
      drawBackground(cr, p);
      drawCurves(cr, p, ch, d, options.frames);
      drawAxes(cr, anim, p, ch);
      drawLegend(cr, p, ch, d, options.frames);
    }
  });
}

}  // namespace fcd
