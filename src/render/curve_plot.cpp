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
constexpr double kMarginTop = 44, kMarginBottom = 48;
constexpr double kMinMarginLeft = 56, kMinMarginRight = 24;
constexpr double kLegendGap = 12;  // between the plot area and its legend
constexpr double kCellPad = 4;     // kept clear at a cell's edges
constexpr double kRow = 16;        // legend line pitch
constexpr double kTickFont = 11, kLabelFont = 12, kTitleFont = 15, kLegendFont = 11;
constexpr double kBarWidth = 12;
constexpr int kBarTicks = 4;  // intervals of the frames labelled beside a colour bar
constexpr Rgb kInk{0.15, 0.15, 0.17};
constexpr Rgb kGrid{1, 1, 1};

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

Polyline keyPolyline(const FactorCurve& curve, double scale) {
  Polyline p;
  for (const double s : sampleCoordinates({&curve}))
    p.points.push_back({s, scale * curve.evaluate(s).value});
  return p;
}

// The corners of the keys the frame lies between (as version 1 drew them) and of every key
// the blend reads (a smooth blend reads up to four).
Polyline blendPolyline(const Channel& ch, double frame, const KeyBlend& blend) {
  Polyline p;
  std::vector<const FactorCurve*> curves;
  const KeyBlend around = keyWeightsAt(ch, frame);
  for (int i = 0; i < around.count; ++i) curves.push_back(&ch.keys[around.key[i]].curve);
  for (int i = 0; i < blend.count; ++i) curves.push_back(&ch.keys[blend.key[i]].curve);
  const auto s_values = sampleCoordinates(curves);
  for (const double s : s_values) p.points.push_back({s, sampleChannel(ch, blend, s).value});
  return p;
}

// The control points as (coordinate, value × scale): Greville abscissae for the values form.
std::vector<Vec2> controlPoints(const FactorCurve& c, double scale) {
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
    out.push_back({s, scale * f[i]});
  }
  return out;
}

double neutralValue(const Target& t) {
  return t.op == Op::Scale || t.op == Op::Mask ? 1.0 : 0.0;
}

// Panels number the channels of every deformer in order.
const Channel& channelAt(const Animation& anim, std::size_t index) {
  return *anim.allChannels().at(index);
}

const DeformerSpec& deformerOf(const Animation& anim, std::size_t index) {
  for (const DeformerSpec& d : anim.deformers) {
    if (index < d.channels.size()) return d;
    index -= d.channels.size();
  }
  return anim.deformers.back();
}

// The frames the key colours run between: the first key's to the last's, or the description's
// range for a single key.
void colorRange(const Animation& anim, const Channel& ch, double& a, double& b) {
  a = ch.keys.front().frame;
  b = ch.keys.back().frame;
  if (!(b > a)) {
    a = anim.frames.start;
    b = anim.frames.end;
  }
}

// Where |frame| sits from the first key to the last, for its colour.
double keyPosition(const Animation& anim, const Channel& ch, double frame) {
  double a = 0, b = 0;
  colorRange(anim, ch, a, b);
  return b > a ? std::clamp((frame - a) / (b - a), 0.0, 1.0) : 0.0;
}

std::string frameText(double frame) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.12g", frame);  // 1234567, not 1.23457e+06
  return buf;
}

std::string frameLabel(double frame) {
  return "frame " + frameText(frame);
}

// Everything one panel draws, in data coordinates.
struct PanelData {
  std::vector<Polyline> keys;  // Keys: one per key. TimeCurve: f(t) alone
  std::vector<std::vector<Vec2>> controls;
  std::vector<Polyline> blends;  // Keys: one per --frames. TimeCurve: one point per --frames
  std::vector<Rgb> key_colors, blend_colors;
};

// The frames a time-curve panel spans: the description's range and every --frames.
void timeRange(const Animation& anim, const std::vector<double>& frames, double& lo, double& hi) {
  lo = anim.frames.start;
  hi = anim.frames.end;
  for (const double f : frames) {
    lo = std::min(lo, static_cast<double>(f));
    hi = std::max(hi, static_cast<double>(f));
  }
}

// A function of the frame: the time curve f(t), or for |offset| the offset o(t).
PanelData timePanelData(const Animation& anim, const Channel& ch, const std::vector<double>& frames,
                        bool offset) {
  PanelData d;
  double lo = 0, hi = 0;
  timeRange(anim, frames, lo, hi);
  const FactorCurve& tc = offset ? *ch.offset : *ch.time_curve;
  const auto at = [&](double f) {
    return offset ? offsetAt(ch, f, anim.frames) : timeFactor(ch, f, anim.frames);
  };
  std::vector<double> t;
  for (int i = 0; i <= kSamples; ++i) t.push_back(lo + (hi - lo) * i / kSamples);
  std::vector<double> breaks;
  addBreakpoints(tc, breaks);
  const double span = static_cast<double>(anim.frames.end) - anim.frames.start;
  for (const double b : breaks) t.push_back(tc.isPointsForm() ? b : anim.frames.start + b * span);
  std::erase_if(t, [&](double x) { return !(x >= lo && x <= hi); });
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  Polyline line;
  for (const double f : t) line.points.push_back({f, at(f)});
  d.keys.push_back(std::move(line));
  d.key_colors.push_back(kInk);
  for (const double f : frames) {
    d.blends.push_back(Polyline{{{f, at(f)}}});
    d.blend_colors.push_back(keyColor(keyPosition(anim, ch, f)));
  }
  return d;
}

// |scale|: PanelLayout::value_scale, the channel's amplitude.
PanelData keyPanelData(const Animation& anim, const Channel& ch, const std::vector<double>& frames,
                       double scale) {
  PanelData d;
  for (const Key& k : ch.keys) {
    d.keys.push_back(keyPolyline(k.curve, scale));
    d.controls.push_back(controlPoints(k.curve, scale));
    d.key_colors.push_back(keyColor(keyPosition(anim, ch, k.frame)));
  }
  for (const double f : frames) {
    d.blends.push_back(blendPolyline(ch, f, keyBlendAt(ch, f, anim.frames)));
    d.blend_colors.push_back(keyColor(keyPosition(anim, ch, f)));
  }
  return d;
}

PanelData panelData(const Animation& anim, const PanelLayout& p,
                    const std::vector<double>& frames) {
  const Channel& ch = channelAt(anim, p.channel);
  return p.kind == PanelKind::Keys ? keyPanelData(anim, ch, frames, p.value_scale)
                                   : timePanelData(anim, ch, frames, p.kind == PanelKind::Offset);
}

// The vertical range: the data and the neutral value (0 or 1; both for a time curve).
Ticks factorTicks(const PanelData& d, double neutral_lo, double neutral_hi) {
  double lo = neutral_lo, hi = neutral_hi;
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

std::string verticalLabel(const Animation& anim, const PanelLayout& p) {
  if (p.kind == PanelKind::TimeCurve) return "time factor f(t)";
  if (p.kind == PanelKind::Offset) return "offset o(t) (coordinate units)";
  const Target& t = channelAt(anim, p.channel).target;
  const std::string axis(1, "xyz"[t.axis]);
  const std::string unit = deformerOf(anim, p.channel).radians ? " (radians)" : " (degrees)";
  switch (t.op) {
    case Op::Translate:
      return "translation along " + axis + " (world units)";
    case Op::Scale:
      return "scale along " + axis + " (factor)";
    case Op::Rotate:
      return "rotation about " + axis + unit;
    case Op::Bend:
      return "bend about " + axis + unit;
    case Op::Mask:
      return "mask weight";
  }
  return "";
}

std::string horizontalLabel(const Animation& anim, const PanelLayout& p) {
  if (p.kind != PanelKind::Keys) return "frame";
  const Target& t = channelAt(anim, p.channel).target;
  return std::string(1, "uvw"[t.coord]) + ": normalised " + "xyz"[t.coord] + " coordinate";
}

std::string panelTitle(const Channel& ch, PanelKind kind) {
  std::string title = ch.target.name();
  if (!ch.name.empty()) title += "  " + ch.name;
  if (kind == PanelKind::TimeCurve) title += ": time curve";
  if (kind == PanelKind::Offset) title += ": offset";
  return title;
}

std::string panelNote(const Channel& ch, PanelKind kind) {
  if (kind == PanelKind::Offset) return "keys read at s \u2212 o(t)";
  if (kind == PanelKind::TimeCurve) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "value = %g \u00d7 keys \u00d7 f(t)", ch.amplitude);
    return buf;
  }
  std::string note;
  if (ch.amplitude != 1.0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "keys \u00d7 amplitude %g", ch.amplitude);
    note = buf;
  }
  if (ch.time_curve) note += std::string(note.empty() ? "" : ", ") + "f(t): next panel";
  if (ch.offset) note += std::string(note.empty() ? "" : ", ") + "o(t): a panel after";
  if (ch.interpolation == Interpolation::Step)
    note += std::string(note.empty() ? "" : ", ") + "step";
  return note;
}

Rect unite(const Rect& a, const Rect& b) {
  if (a.w <= 0 && a.h <= 0) return b;
  const double x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
  return {x0, y0, std::max(a.right(), b.right()) - x0, std::max(a.bottom(), b.bottom()) - y0};
}

// The legend's content before it is placed: its entries and style.
struct LegendPlan {
  LegendStyle style = LegendStyle::List;
  std::vector<LegendEntry> entries;
  double width = 0;  // of everything it draws
};

constexpr double kMarkWidth = 20, kMarkText = 26;  // a mark's length; text starts this far in

LegendPlan planLegend(const Animation& anim, const PanelLayout& p, const PanelData& d,
                      const std::vector<double>& frames, double available_h, const TextMeasure& m) {
  const Channel& ch = channelAt(anim, p.channel);
  LegendPlan plan;
  if (p.kind != PanelKind::Keys) {
    plan.entries.push_back(
        {LegendEntry::Line, kInk, p.kind == PanelKind::Offset ? "o(t)" : "f(t)", 0});
    if (!frames.empty()) plan.entries.push_back({LegendEntry::Dot, kInk, "at --frames", 0});
  } else {
    for (size_t k = 0; k < ch.keys.size(); ++k)
      plan.entries.push_back(
          {LegendEntry::Line, d.key_colors[k], frameLabel(ch.keys[k].frame) + " key", 0});
    for (size_t i = 0; i < frames.size(); ++i)
      plan.entries.push_back({LegendEntry::Dashed, d.blend_colors[i], frameLabel(frames[i]), 0});
    const double list_h = kRow * static_cast<double>(plan.entries.size());
    if (ch.keys.size() > kMaxListedKeys || list_h > available_h) {
      plan.style = LegendStyle::ColorBar;
      plan.entries.clear();
      plan.entries.push_back({LegendEntry::Line, kInk, "key", 0});
      if (!frames.empty()) plan.entries.push_back({LegendEntry::Dashed, kInk, "blend", 0});
    }
  }
  for (const LegendEntry& e : plan.entries)
    plan.width = std::max(plan.width, kMarkText + m.width(e.text, kLegendFont));
  if (plan.style == LegendStyle::ColorBar) {
    double a = 0, b = 0;
    colorRange(anim, ch, a, b);
    double labels =
        std::max(m.width(frameText(a), kLegendFont), m.width(frameText(b), kLegendFont));
    const Ticks t = niceTicks(a, b, kBarTicks);
    for (const double v : t.values) labels = std::max(labels, m.width(frameText(v), kLegendFont));
    plan.width =
        std::max({plan.width, 4 + kBarWidth + 4 + labels, m.width("key frame", kLegendFont)});
  }
  return plan;
}

// Places |plan| with its top left at (x, y), within |bottom|.
LegendLayout placeLegend(const Animation& anim, const PanelLayout& p, const LegendPlan& plan,
                         double x, double y, double bottom, const TextMeasure& m) {
  LegendLayout l;
  l.style = plan.style;
  l.entries = plan.entries;
  const auto addEntry = [&](LegendEntry& e, double centre) {
    e.y = centre;
    const Rect mark{x, centre - 3, kMarkWidth, 6};
    l.box = unite(l.box, mark);
    l.box = unite(l.box, m.box(e.text, kLegendFont, false, x + kMarkText, centre, 0, 0.5));
  };
  if (plan.style == LegendStyle::List) {
    double row = y + kRow / 2;
    for (LegendEntry& e : l.entries) {
      addEntry(e, row);
      row += kRow;
    }
    return l;
  }
  const Channel& ch = channelAt(anim, p.channel);
  colorRange(anim, ch, l.frame_lo, l.frame_hi);
  l.caption = "key frame";
  l.box = m.box(l.caption, kLegendFont, false, x, y, 0, 0);
  const double entries_h = kRow * static_cast<double>(l.entries.size());
  const double bar_top = y + kRow + 2;
  const double bar_bottom = std::min(p.y + p.h, bottom - entries_h - 4);
  l.bar = {x + 4, bar_top, kBarWidth, std::max(4.0, bar_bottom - bar_top)};
  l.box = unite(l.box, {l.bar.x - 4, l.bar.y, l.bar.w + 4, l.bar.h});  // key ticks at its left
  // The ends, and nice frames between them that keep clear of the labels already there.
  l.bar_labels = {l.frame_lo};
  if (l.frame_hi > l.frame_lo) l.bar_labels.push_back(l.frame_hi);
  const Ticks t = niceTicks(l.frame_lo, l.frame_hi, kBarTicks);  // as planLegend measured
  for (const double v : t.values) {
    bool clear = true;
    for (const double u : l.bar_labels) clear = clear && std::abs(l.barY(v) - l.barY(u)) >= 14;
    if (clear) l.bar_labels.push_back(v);
  }
  for (const double v : l.bar_labels)
    l.box =
        unite(l.box, m.box(frameText(v), kLegendFont, false, l.bar.right() + 4, l.barY(v), 0, 0.5));
  double row = l.bar.bottom() + 4 + kRow / 2;
  for (LegendEntry& e : l.entries) {
    addEntry(e, row);
    row += kRow;
  }
  return l;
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
  for (size_t i = 0; i < cps.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    const double r = std::clamp(3.0 * std::sqrt(w), 1.5, 9.0);  // area proportional to weight
    cairo_new_sub_path(cr);
    cairo_arc(cr, p.xAt(cps[i].x), p.yAt(cps[i].y), r, 0, 2 * std::numbers::pi);
  }
  setColor(cr, color, 0.45);
  cairo_fill(cr);
}

void drawCurves(cairo_t* cr, const Animation& anim, const PanelLayout& p, const PanelData& d) {
  cairo_save(cr);
  cairo_rectangle(cr, p.x, p.y, p.w, p.h);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  if (p.kind == PanelKind::Keys) {
    const Channel& ch = channelAt(anim, p.channel);
    for (size_t k = 0; k < d.keys.size(); ++k)
      drawControls(cr, p, d.controls[k], ch.keys[k].curve.weights(), d.key_colors[k]);
  }
  cairo_set_line_width(cr, 2);
  for (size_t k = 0; k < d.keys.size(); ++k) {
    setColor(cr, d.key_colors[k]);
    linePath(cr, p, d.keys[k].points);
    cairo_stroke(cr);
  }
  if (p.kind != PanelKind::Keys) {
    for (size_t i = 0; i < d.blends.size(); ++i) {
      const Vec2 q = d.blends[i].points.front();
      cairo_arc(cr, p.xAt(q.x), p.yAt(q.y), 4, 0, 2 * std::numbers::pi);
      setColor(cr, d.blend_colors[i]);
      cairo_fill(cr);
    }
  } else {
    const double dash[] = {6, 4};
    cairo_set_dash(cr, dash, 2, 0);
    for (size_t i = 0; i < d.blends.size(); ++i) {
      setColor(cr, d.blend_colors[i]);
      linePath(cr, p, d.blends[i].points);
      cairo_stroke(cr);
    }
  }
  cairo_restore(cr);
}

void drawAxes(cairo_t* cr, const PanelLayout& p) {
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
  useFont(cr, kTickFont);
  for (const double v : p.f_ticks.values)
    drawText(cr, p.x - 8, p.yAt(v), tickLabel(v, p.f_ticks.step), 1, 0.5);
  for (const double v : p.s_ticks.values)
    drawText(cr, p.xAt(v), p.y + p.h + 8, tickLabel(v, p.s_ticks.step), 0.5, 0);
  useFont(cr, kLabelFont);
  drawText(cr, p.x + p.w / 2, p.y + p.h + 26, p.h_label, 0.5, 0);
  cairo_save(cr);
  cairo_translate(cr, p.v_label_box.x, p.y + p.h / 2);
  cairo_rotate(cr, -std::numbers::pi / 2);
  drawText(cr, 0, 0, p.v_label, 0.5, 0);
  cairo_restore(cr);
  useFont(cr, kTitleFont, true);
  drawText(cr, p.title_box.x, p.y - 26, p.title, 0, 0.5);
  useFont(cr, kTickFont);
  if (!p.note.empty()) drawText(cr, p.x + p.w, p.y - 8, p.note, 1, 1);
}

void drawMark(cairo_t* cr, const LegendEntry& e, double x) {
  setColor(cr, e.color);
  if (e.mark == LegendEntry::Dot) {
    cairo_arc(cr, x + kMarkWidth / 2, e.y, 3, 0, 2 * std::numbers::pi);
    cairo_fill(cr);
    return;
  }
  cairo_set_line_width(cr, 2);
  const double dash[] = {4, 3};
  cairo_set_dash(cr, dash, e.mark == LegendEntry::Dashed ? 2 : 0, 0);
  cairo_move_to(cr, x, e.y);
  cairo_line_to(cr, x + kMarkWidth, e.y);
  cairo_stroke(cr);
  cairo_set_dash(cr, dash, 0, 0);
}

void drawLegend(cairo_t* cr, const Animation& anim, const PanelLayout& p) {
  const LegendLayout& l = p.legend;
  const double x = p.x + p.w + kLegendGap;
  useFont(cr, kLegendFont);
  for (const LegendEntry& e : l.entries) {
    drawMark(cr, e, x);
    setColor(cr, kInk);
    drawText(cr, x + kMarkText, e.y, e.text, 0, 0.5);
  }
  if (l.style != LegendStyle::ColorBar) return;
  setColor(cr, kInk);
  drawText(cr, x, l.bar.y - kRow - 2, l.caption, 0, 0);
  // The bar: one band per pixel row, so that every format shows the same colours.
  const int rows = std::max(1, static_cast<int>(std::ceil(l.bar.h)));
  for (int i = 0; i < rows; ++i) {
    const double y0 = l.bar.y + l.bar.h * i / rows, y1 = l.bar.y + l.bar.h * (i + 1) / rows;
    setColor(cr, keyColor(1.0 - (i + 0.5) / rows));
    cairo_rectangle(cr, l.bar.x, y0, l.bar.w, y1 - y0);
    cairo_fill(cr);
  }
  setColor(cr, kInk);
  cairo_set_line_width(cr, 1);
  for (const Key& k : channelAt(anim, p.channel).keys) {
    if (!(k.frame >= l.frame_lo && k.frame <= l.frame_hi)) continue;  // a lone key off the range
    cairo_move_to(cr, l.bar.x - 4, l.barY(k.frame));
    cairo_line_to(cr, l.bar.x, l.barY(k.frame));
  }
  cairo_stroke(cr);
  for (const double v : l.bar_labels)
    drawText(cr, l.bar.right() + 4, l.barY(v), frameText(v), 0, 0.5);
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
  t = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0) * kLast;
  const int i = std::min(static_cast<int>(t), kLast - 1);
  const double u = t - i;
  const Rgb a = kStops[i], b = kStops[i + 1];
  return {a.r + u * (b.r - a.r), a.g + u * (b.g - a.g), a.b + u * (b.b - a.b)};
}

PlotLayout layoutCurvePlot(const Animation& anim, const PlotOptions& options) {
  const std::vector<const Channel*> channels = anim.allChannels();
  if (channels.empty()) fail(ErrorKind::DataInvalid, "", "the description has no channels to plot");
  PlotLayout layout;
  for (size_t c = 0; c < channels.size(); ++c) {
    PanelLayout p;
    p.channel = c;
    p.value_scale = channels[c]->amplitude;
    layout.panels.push_back(p);
    if (channels[c]->time_curve) {
      p.kind = PanelKind::TimeCurve;
      p.value_scale = 1;
      layout.panels.push_back(p);
    }
    if (channels[c]->offset) {
      p.kind = PanelKind::Offset;
      p.value_scale = 1;
      layout.panels.push_back(p);
    }
  }
  const int n = static_cast<int>(layout.panels.size());
  const int cols = std::min(n, kPlotColumns), rows = (n + cols - 1) / cols;
  layout.width = options.width > 0 ? options.width : cols * kPlotPanelWidth;
  layout.height = options.height > 0 ? options.height : rows * kPlotPanelHeight;
  const double cell_w = static_cast<double>(layout.width) / cols;
  const double cell_h = static_cast<double>(layout.height) / rows;
  const TextMeasure m;

  // The axes and their labels, which do not depend on where the panel goes.
  std::vector<PanelData> data;
  double tick_w = 0, v_label_h = 0;
  for (PanelLayout& p : layout.panels) {
    data.push_back(panelData(anim, p, options.frames));
    if (p.kind == PanelKind::Keys) {
      p.s_ticks = niceTicks(0, 1, 5);
      const double neutral = neutralValue(channelAt(anim, p.channel).target);
      p.f_ticks = factorTicks(data.back(), neutral, neutral);
    } else {
      double lo = 0, hi = 0;
      timeRange(anim, options.frames, lo, hi);
      p.s_ticks = niceTicks(lo, hi, 5);
      p.f_ticks = p.kind == PanelKind::Offset ? factorTicks(data.back(), 0, 0)
                                              : factorTicks(data.back(), 0, 1);
    }
    for (const double v : p.f_ticks.values)
      tick_w = std::max(tick_w, m.width(tickLabel(v, p.f_ticks.step), kTickFont));
    p.v_label = verticalLabel(anim, p);
    p.h_label = horizontalLabel(anim, p);
    v_label_h = std::max(v_label_h, m.box(p.v_label, kLabelFont, false, 0, 0, 0, 0).h);
  }
  // Room left of the plot areas for the vertical label and the tick labels; below them for the
  // tick labels and the horizontal label (fixed: one line each).
  const double margin_left = std::max(kMinMarginLeft, 8 + v_label_h + 8 + tick_w + 8);
  const double h = std::floor(cell_h - kMarginTop - kMarginBottom);
  // Room right of them for the widest legend: measured, so that none is cut off.
  const double legend_room = cell_h - kMarginTop - kCellPad;
  std::vector<LegendPlan> plans;
  double legend_w = 0;
  for (size_t i = 0; i < layout.panels.size(); ++i) {
    plans.push_back(planLegend(anim, layout.panels[i], data[i], options.frames, legend_room, m));
    legend_w = std::max(legend_w, plans.back().width);
  }
  const double margin_right = std::max(kMinMarginRight, kLegendGap + legend_w + 8);
  const double w = std::floor(cell_w - margin_left - margin_right);
  if (w < 40 || h < 40)
    fail(ErrorKind::Usage, "--size",
         "too small for " + std::to_string(n) + " panels with their labels and legends (at least " +
             std::to_string(cols * static_cast<int>(std::ceil(margin_left + margin_right + 40))) +
             "x" + std::to_string(rows * static_cast<int>(kMarginTop + kMarginBottom + 40)) + ")");

  for (int i = 0; i < n; ++i) {
    PanelLayout& p = layout.panels[static_cast<size_t>(i)];
    const Channel& ch = channelAt(anim, p.channel);
    p.cell = {std::floor((i % cols) * cell_w), std::floor((i / cols) * cell_h), std::floor(cell_w),
              std::floor(cell_h)};
    p.x = p.cell.x + margin_left;
    p.y = p.cell.y + kMarginTop;
    p.w = w;
    p.h = h;
    const double inner_right = p.cell.right() - kCellPad;
    p.title = m.fit(panelTitle(ch, p.kind), inner_right - p.x, kTitleFont, true);
    p.title_box = m.box(p.title, kTitleFont, true, p.x, p.y - 26, 0, 0.5);
    p.note = m.fit(panelNote(ch, p.kind), p.w, kTickFont);
    if (!p.note.empty()) p.note_box = m.box(p.note, kTickFont, false, p.x + p.w, p.y - 8, 1, 1);
    p.v_label = m.fit(p.v_label, p.h + kMarginBottom / 2, kLabelFont);
    const double v_w = m.width(p.v_label, kLabelFont);
    p.v_label_box = {p.cell.x + 8, p.y + p.h / 2 - v_w / 2, v_label_h, v_w};
    p.h_label = m.fit(p.h_label, p.w, kLabelFont);
    p.legend = placeLegend(anim, p, plans[static_cast<size_t>(i)], p.x + p.w + kLegendGap, p.y,
                           p.cell.bottom() - kCellPad, m);
  }
  return layout;
}

std::string renderCurvePlot(const Animation& anim, const PlotOptions& options,
                            PictureFormat format) {
  const PlotLayout layout = layoutCurvePlot(anim, options);
  return renderPicture(format, layout.width, layout.height, [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    for (const PanelLayout& p : layout.panels) {
      const PanelData d = panelData(anim, p, options.frames);
      drawBackground(cr, p);
      drawCurves(cr, anim, p, d);
      drawAxes(cr, p);
      drawLegend(cr, anim, p);
    }
  });
}

}  // namespace fcd
