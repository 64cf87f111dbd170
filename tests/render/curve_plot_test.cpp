#include "render/curve_plot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "anim/animation.h"
#include "core/error.h"
#include "render/picture_read.h"
#include "support/golden.h"

namespace fcd {
namespace {

using test::Image;
using test::Pixel;

Animation oneChannel(const std::string& target, const std::string& keys) {
  return parseAnimation(R"({"version": 1, "frames": {"start": 1, "end": 11}, "channels": [
      {"target": ")" + target +
                            R"(", "keys": [)" + keys + "]}]}",
                        "test.json");
}

bool near(const Pixel& p, Rgb c, int tolerance) {
  return std::abs(p.r - static_cast<int>(std::lround(c.r * 255))) <= tolerance &&
         std::abs(p.g - static_cast<int>(std::lround(c.g * 255))) <= tolerance &&
         std::abs(p.b - static_cast<int>(std::lround(c.b * 255))) <= tolerance;
}

// The centre row of the pixels of colour |c| in column |x| between rows |y0| and |y1|,
// or -1 when there are none.
double rowOf(const Image& img, int x, int y0, int y1, Rgb c, int tolerance = 40) {
  double sum = 0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    if (near(img.at(x, y), c, tolerance)) {
      sum += y;
      ++n;
    }
  return n ? sum / n : -1;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? -1 : v[v.size() / 2];
}

TEST(CurvePlot, SvgIsXmlWithOnePanelPerChannel) {
  const Animation anim = loadAnimation(test::testdata("anim/taper_twist.json"));
  const PlotOptions options;
  const std::string svg = renderCurvePlot(anim, options, PictureFormat::Svg);
  std::string error;
  const auto elements = test::parseXml(svg, error);
  ASSERT_EQ(error, "");
  ASSERT_FALSE(elements.empty());
  const PlotLayout layout = layoutCurvePlot(anim, options);
  EXPECT_EQ(elements.front().name, "svg");
  EXPECT_EQ(elements.front().attributes.at("width"), std::to_string(layout.width) + "pt");
  EXPECT_EQ(elements.front().attributes.at("height"), std::to_string(layout.height) + "pt");

  // The plot areas are the only shapes filled with kPanelFill: one per channel, each where the
  // layout puts it.
  std::vector<std::array<double, 4>> panels;
  for (const auto& e : elements) {
    double rgb[3];
    if (e.name != "path" || !test::svgFill(e, rgb)) continue;
    if (std::abs(rgb[0] - kPanelFill.r) > 0.003 || std::abs(rgb[1] - kPanelFill.g) > 0.003 ||
        std::abs(rgb[2] - kPanelFill.b) > 0.003)
      continue;
    std::array<double, 4> box{};
    ASSERT_TRUE(test::svgPathBounds(e.attributes.at("d"), box[0], box[1], box[2], box[3]));
    panels.push_back(box);
  }
  ASSERT_EQ(panels.size(), anim.deformers[0].channels.size());
  for (size_t i = 0; i < panels.size(); ++i) {
    const PanelLayout& p = layout.panels[i];
    EXPECT_NEAR(panels[i][0], p.x, 0.01);
    EXPECT_NEAR(panels[i][1], p.y, 0.01);
    EXPECT_NEAR(panels[i][2], p.x + p.w, 0.01);
    EXPECT_NEAR(panels[i][3], p.y + p.h, 0.01);
  }
  // Three panels sit side by side.
  EXPECT_LT(layout.panels[0].x + layout.panels[0].w, layout.panels[1].x);
  EXPECT_EQ(layout.panels[0].y, layout.panels[2].y);
}

TEST(CurvePlot, PngHasTheRequestedSize) {
  const Animation anim = loadAnimation(test::testdata("anim/taper_twist.json"));
  PlotOptions options;
  options.width = 1000;
  options.height = 360;
  const Image img = test::readPng(renderCurvePlot(anim, options, PictureFormat::Png));
  EXPECT_EQ(img.width, 1000);
  EXPECT_EQ(img.height, 360);
  // Default size: three 480x320 panels in a row.
  const Image def = test::readPng(renderCurvePlot(anim, PlotOptions{}, PictureFormat::Png));
  EXPECT_EQ(def.width, 3 * kPlotPanelWidth);
  EXPECT_EQ(def.height, kPlotPanelHeight);
}

TEST(CurvePlot, PdfIsAPdf) {
  const Animation anim = loadAnimation(test::testdata("anim/taper_twist.json"));
  const std::string pdf = renderCurvePlot(anim, PlotOptions{}, PictureFormat::Pdf);
  EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
  EXPECT_NE(pdf.find("%%EOF"), std::string::npos);
  // No creation date: a run a second later makes the same bytes.
  EXPECT_EQ(pdf.find("/CreationDate"), std::string::npos);
}

// A constant translation of 3 is a horizontal line on the tick mark labelled 3: ticks 0..3
// step 1 (the range includes the neutral 0), and the line's row, found in the pixels, is the
// row of the fourth tick mark from the bottom, also found in the pixels.
TEST(CurvePlot, ConstantCurveIsAHorizontalLineAtItsTick) {
  const Animation anim =
      oneChannel("Tx(u)", R"({"frame": 1, "curve": {"degree": 2, "values": [3, 3, 3]}})");
  const PlotLayout layout = layoutCurvePlot(anim, PlotOptions{});
  const PanelLayout& p = layout.panels[0];
  ASSERT_EQ(p.f_ticks.values.size(), 4u);
  EXPECT_DOUBLE_EQ(p.f_ticks.values.front(), 0);
  EXPECT_DOUBLE_EQ(p.f_ticks.step, 1);
  const Image img = test::readPng(renderCurvePlot(anim, PlotOptions{}, PictureFormat::Png));
  ASSERT_EQ(img.width, layout.width);

  std::vector<double> rows;
  for (int x = static_cast<int>(p.x) + 4; x < static_cast<int>(p.x + p.w) - 4; ++x)
    rows.push_back(rowOf(img, x, static_cast<int>(p.y), static_cast<int>(p.y + p.h), keyColor(0)));
  ASSERT_EQ(std::count(rows.begin(), rows.end(), -1.0), 0) << "the line has gaps";
  const auto [lo, hi] = std::minmax_element(rows.begin(), rows.end());
  EXPECT_LT(*hi - *lo, 1.01) << "the line is not horizontal";
  const double line_row = median(rows);

  // Tick marks: runs of dark pixels in the column just left of the plot area.
  std::vector<double> ticks;
  const int tick_x = static_cast<int>(p.x) - 3;
  for (int y = static_cast<int>(p.y); y <= static_cast<int>(p.y + p.h);) {
    if (img.at(tick_x, y).r > 128) {
      ++y;
      continue;
    }
    double sum = 0, weight = 0;
    for (; y <= static_cast<int>(p.y + p.h) && img.at(tick_x, y).r <= 250; ++y) {
      sum += y * (255.0 - img.at(tick_x, y).r);
      weight += 255.0 - img.at(tick_x, y).r;
    }
    ticks.push_back(sum / weight);
  }
  ASSERT_EQ(ticks.size(), 4u);
  EXPECT_NEAR(line_row, ticks[0], 1.0) << "ticks from the top: 3, 2, 1, 0";
  EXPECT_NEAR(line_row, p.yAt(3), 1.0);
  EXPECT_NEAR(ticks[3], p.yAt(0), 1.0);
}

// A points-form curve is drawn through the parameter solve: at s = 0.5 the line is at
// f(0.5), well away from its control polygon there.
TEST(CurvePlot, PointsCurveIsDrawnAsTheCurveNotItsPolygon) {
  const Animation anim = oneChannel(
      "Ty(v)", R"({"frame": 1, "curve": {"degree": 2, "points": [[0, 0], [0.1, 4], [1, 0]]}})");
  const FactorCurve& curve = anim.deformers[0].channels[0].keys[0].curve;
  const double f = curve.evaluate(0.5).value;
  const double polygon = 4 - 0.4 / 0.9 * 4;  // the control polygon's value at 0.5
  const PlotLayout layout = layoutCurvePlot(anim, PlotOptions{});
  const PanelLayout& p = layout.panels[0];
  ASSERT_GT(std::abs(p.yAt(f) - p.yAt(polygon)), 10) << "the test needs them apart";
  const Image img = test::readPng(renderCurvePlot(anim, PlotOptions{}, PictureFormat::Png));
  const int x = static_cast<int>(std::lround(p.xAt(0.5)));
  const double row =
      rowOf(img, x, static_cast<int>(p.y), static_cast<int>(p.y + p.h), keyColor(0), 30);
  EXPECT_NEAR(row, p.yAt(f), 1.5);
}

// --frames adds the blend at that frame as a dashed line: halfway between keys 0 and 2 it is
// the constant 1, drawn in the colour halfway along the key colours, with gaps.
TEST(CurvePlot, BlendedFrameIsADashedLineAtTheBlend) {
  const Animation anim = oneChannel("Rz(w)", R"(
      {"frame": 1, "curve": {"degree": 1, "values": [0, 0]}},
      {"frame": 11, "curve": {"degree": 1, "values": [2, 2]}})");
  PlotOptions options;
  options.frames = {6};
  const PlotLayout layout = layoutCurvePlot(anim, options);
  const PanelLayout& p = layout.panels[0];
  const Image img = test::readPng(renderCurvePlot(anim, options, PictureFormat::Png));
  int on = 0, total = 0;
  std::vector<double> rows;
  for (int x = static_cast<int>(p.x) + 4; x < static_cast<int>(p.x + p.w) - 4; ++x, ++total) {
    const double r =
        rowOf(img, x, static_cast<int>(p.y), static_cast<int>(p.y + p.h), keyColor(0.5), 30);
    if (r < 0) continue;
    ++on;
    rows.push_back(r);
  }
  EXPECT_NEAR(median(rows), p.yAt(1), 1.0);
  EXPECT_GT(on, total * 4 / 10) << "dashes 6 on, 4 off";
  EXPECT_LT(on, total * 8 / 10) << "a dashed line has gaps";
  // Without --frames there is no such line.
  const Image plain = test::readPng(renderCurvePlot(anim, PlotOptions{}, PictureFormat::Png));
  EXPECT_LT(rowOf(plain, static_cast<int>(p.x + p.w / 2), static_cast<int>(p.y),
                  static_cast<int>(p.y + p.h), keyColor(0.5), 30),
            0);
}

TEST(CurvePlot, RefusesNothingToPlotAndTooSmallSizes) {
  const Animation empty = parseAnimation(
      R"({"version": 1, "frames": {"start": 1, "end": 2}, "channels": []})", "empty.json");
  try {
    layoutCurvePlot(empty, PlotOptions{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
  }
  const Animation anim = loadAnimation(test::testdata("anim/taper_twist.json"));
  PlotOptions tiny;
  tiny.width = 300;
  tiny.height = 100;
  try {
    layoutCurvePlot(anim, tiny);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
  }
}

// A channel with |n| keys, frames 1, 2, ..., each a constant curve of value k.
std::string keysText(int n, double first_frame = 1) {
  std::string keys;
  for (int k = 0; k < n; ++k) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  R"(%s{"frame": %.17g, "curve": {"degree": 1, "values": [%d, %d]}})", k ? "," : "",
                  first_frame + k, k, k);
    keys += buf;
  }
  return keys;
}

void expectInside(const Rect& r, const Rect& outer, const std::string& what) {
  EXPECT_TRUE(r.inside(outer)) << what << " (" << r.x << ", " << r.y << ", " << r.w << " x " << r.h
                               << ") is not inside (" << outer.x << ", " << outer.y << ", "
                               << outer.w << " x " << outer.h << ")";
}

// Every label and legend of every panel lies inside the panel's cell, which lies inside the
// picture; the legend sits right of the plot area; and the picture's last columns are blank
// (nothing drawn runs off its right edge).
void expectEverythingInside(const Animation& anim, const PlotOptions& options) {
  const PlotLayout layout = layoutCurvePlot(anim, options);
  const Rect canvas{0, 0, static_cast<double>(layout.width), static_cast<double>(layout.height)};
  for (size_t i = 0; i < layout.panels.size(); ++i) {
    const PanelLayout& p = layout.panels[i];
    SCOPED_TRACE("panel " + std::to_string(i));
    expectInside(p.cell, canvas, "cell");
    expectInside({p.x, p.y, p.w, p.h}, p.cell, "plot area");
    expectInside(p.legend.box, p.cell, "legend");
    expectInside(p.title_box, p.cell, "title");
    expectInside(p.v_label_box, p.cell, "vertical label");
    if (!p.note.empty()) expectInside(p.note_box, p.cell, "note");
    EXPECT_GE(p.legend.box.x, p.x + p.w) << "the legend is right of the plot area";
    EXPECT_FALSE(p.legend.entries.empty());
  }
  const Image img = test::readPng(renderCurvePlot(anim, options, PictureFormat::Png));
  ASSERT_EQ(img.width, layout.width);
  for (int y = 0; y < img.height; ++y)
    for (int x = img.width - 2; x < img.width; ++x)
      ASSERT_EQ(img.at(x, y).r + img.at(x, y).g + img.at(x, y).b, 3 * 255) << x << ", " << y;
}

TEST(CurvePlot, LegendsAndLabelsStayInsideThePicture) {
  {
    SCOPED_TRACE("long frame numbers in the legend");
    const Animation anim = oneChannel("Tx(u)", keysText(4, 123456789.25));
    expectEverythingInside(anim, PlotOptions{});
    PlotOptions small;
    small.width = 420;
    small.height = 240;
    expectEverythingInside(anim, small);
  }
  {
    SCOPED_TRACE("a long channel name");
    const Animation anim = parseAnimation(
        R"js({"version": 1, "frames": {"start": 1, "end": 11}, "channels": [
        {"target": "Ry(w)", "name": ")js" +
            std::string(300, 'n') + R"js(", "amplitude": 2.5, "keys": [)js" + keysText(3) + "]}]}",
        "long.json");
    expectEverythingInside(anim, PlotOptions{});
  }
  {
    SCOPED_TRACE("many keys: a colour bar");
    const Animation anim = oneChannel("Sx(w)", keysText(40, 1000000));
    PlotOptions options;
    options.frames = {1000005, 1000020};
    expectEverythingInside(anim, options);
  }
  {
    SCOPED_TRACE("few keys, many --frames");
    const Animation anim = oneChannel("Sx(w)", keysText(3));
    PlotOptions options;
    for (int f = 1; f <= 16; ++f) options.frames.push_back(f);
    expectEverythingInside(anim, options);
    EXPECT_EQ(layoutCurvePlot(anim, options).panels[0].legend.style, LegendStyle::ColorBar)
        << "19 lines do not fit the panel's height";
  }
  {
    SCOPED_TRACE("one key outside the frame range, many --frames");
    const Animation anim = oneChannel("Tz(v)", keysText(1, 100));
    PlotOptions options;
    for (int f = 1; f <= 16; ++f) options.frames.push_back(f * 3);
    expectEverythingInside(anim, options);
  }
  {
    SCOPED_TRACE("the example, three panels in a narrow picture");
    const Animation anim = loadAnimation(test::testdata("anim/taper_twist.json"));
    PlotOptions options;
    options.width = 1000;
    options.height = 300;
    options.frames = {12, 24, 36};
    expectEverythingInside(anim, options);
  }
}

// The right margin grows with the legend's text: a longer frame label, a narrower plot area.
TEST(CurvePlot, RightMarginIsMeasuredFromTheLegend) {
  const PlotLayout short_names = layoutCurvePlot(oneChannel("Tx(u)", keysText(2)), PlotOptions{});
  const PlotLayout long_names =
      layoutCurvePlot(oneChannel("Tx(u)", keysText(2, 123456789.25)), PlotOptions{});
  const PanelLayout& a = short_names.panels[0];
  const PanelLayout& b = long_names.panels[0];
  EXPECT_LT(b.w, a.w);
  EXPECT_GT(b.legend.box.w, a.legend.box.w + 30);
  EXPECT_NEAR(a.cell.right() - a.legend.box.right(), b.cell.right() - b.legend.box.right(), 1.0);
}

// Key curves are drawn in the channel's unit with the amplitude applied: a constant key of
// value c in a channel of amplitude a is the horizontal line at a * c on the vertical axis.
TEST(CurvePlot, KeyCurvesAreScaledByTheAmplitude) {
  const double a = 30, c = 2;
  const Animation anim = parseAnimation(
      R"js({"version": 1, "frames": {"start": 1, "end": 11}, "channels": [
      {"target": "Rz(w)", "amplitude": 30, "keys": [
        {"frame": 1, "curve": {"degree": 1, "values": [2, 2]}}]}]})js",
      "amp.json");
  const PlotLayout layout = layoutCurvePlot(anim, PlotOptions{});
  const PanelLayout& p = layout.panels[0];
  EXPECT_EQ(p.value_scale, a);
  EXPECT_EQ(p.v_label, "rotation about z (degrees)");
  EXPECT_GE(p.f_ticks.hi, a * c);
  EXPECT_LE(p.f_ticks.hi, 1.2 * a * c) << "the axis spans the scaled curve, not 0..2";
  const Image img = test::readPng(renderCurvePlot(anim, PlotOptions{}, PictureFormat::Png));
  std::vector<double> rows;
  for (int x = static_cast<int>(p.x) + 10; x < static_cast<int>(p.x + p.w) - 10; x += 7)
    rows.push_back(rowOf(img, x, static_cast<int>(p.y), static_cast<int>(p.y + p.h), keyColor(0)));
  EXPECT_NEAR(median(rows), p.yAt(a * c), 1.0);
  EXPECT_GT(std::abs(p.yAt(a * c) - p.yAt(c)), 50) << "the unscaled value is far from it";
}

// A time curve gets its own panel against the frame: f(t) of a degree-1 values curve [0, 1]
// is the straight line from (start, 0) to (end, 1); at the middle frame it is at 0.5.
TEST(CurvePlot, TimeCurveHasItsOwnPanel) {
  const Animation anim = parseAnimation(
      R"js({"version": 1, "frames": {"start": 1, "end": 21}, "channels": [
      {"target": "Tx(u)", "amplitude": 4, "time_curve": {"degree": 1, "values": [0, 1]},
       "keys": [{"frame": 1, "curve": {"degree": 1, "values": [1, 1]}}]},
      {"target": "Ty(u)", "keys": [{"frame": 1, "curve": {"degree": 1, "values": [1, 1]}}]}]})js",
      "time.json");
  PlotOptions options;
  options.frames = {6};
  const PlotLayout layout = layoutCurvePlot(anim, options);
  ASSERT_EQ(layout.panels.size(), 3u);
  EXPECT_EQ(layout.panels[0].kind, PanelKind::Keys);
  EXPECT_EQ(layout.panels[1].kind, PanelKind::TimeCurve);
  EXPECT_EQ(layout.panels[1].channel, 0u);
  EXPECT_EQ(layout.panels[2].kind, PanelKind::Keys);
  EXPECT_EQ(layout.panels[2].channel, 1u);
  const PanelLayout& t = layout.panels[1];
  EXPECT_EQ(t.s_ticks.lo, 1);
  EXPECT_EQ(t.s_ticks.hi, 21);
  EXPECT_EQ(t.h_label, "frame");
  EXPECT_LE(t.f_ticks.lo, 0);
  EXPECT_GE(t.f_ticks.hi, 1);
  const Image img = test::readPng(renderCurvePlot(anim, options, PictureFormat::Png));
  // The line is drawn in the ink colour, which nothing else inside a plot area uses.
  const Rgb ink{0.15, 0.15, 0.17};
  for (const double frame : {3.0, 11.0, 17.0}) {
    const int x = static_cast<int>(std::lround(t.xAt(frame)));
    EXPECT_NEAR(rowOf(img, x, static_cast<int>(t.y) + 2, static_cast<int>(t.y + t.h) - 2, ink, 30),
                t.yAt((frame - 1) / 20), 1.0)
        << "frame " << frame;
  }
  // The key panel shows amplitude x key (4), and the blend at frame 6 is 4 * 1 * f(6) = 1.
  const PanelLayout& k = layout.panels[0];
  EXPECT_NEAR(rowOf(img, static_cast<int>(k.x + k.w / 2), static_cast<int>(k.y),
                    static_cast<int>(k.y + k.h), keyColor(0)),
              k.yAt(4), 1.0);
}

// A travelling channel's offset gets a panel of its own too: o(t) of points [[1, 0], [21, 0.5]]
// is the line from (1, 0) to (21, 0.5), drawn where that line is.
TEST(CurvePlot, OffsetHasItsOwnPanel) {
  const Animation anim = parseAnimation(
      R"js({"version": 2, "frames": {"start": 1, "end": 21}, "channels": [
      {"target": "Tx(u)", "offset": {"degree": 1, "points": [[1, 0], [21, 0.5]]},
       "keys": [{"frame": 1, "curve": {"degree": 2, "values": [0, 1, 0]}}]}]})js",
      "offset.json");
  PlotOptions options;
  options.frames = {11};
  const PlotLayout layout = layoutCurvePlot(anim, options);
  ASSERT_EQ(layout.panels.size(), 2u);
  EXPECT_EQ(layout.panels[0].kind, PanelKind::Keys);
  EXPECT_EQ(layout.panels[1].kind, PanelKind::Offset);
  const PanelLayout& o = layout.panels[1];
  EXPECT_EQ(o.h_label, "frame");
  EXPECT_EQ(o.v_label, "offset o(t) (coordinate units)");
  EXPECT_EQ(o.title, "Tx(u): offset");
  EXPECT_LE(o.f_ticks.lo, 0);
  EXPECT_GE(o.f_ticks.hi, 0.5);
  const Image img = test::readPng(renderCurvePlot(anim, options, PictureFormat::Png));
  const Rgb ink{0.15, 0.15, 0.17};
  for (const double frame : {3.0, 9.0, 17.0}) {
    const int x = static_cast<int>(std::lround(o.xAt(frame)));
    EXPECT_NEAR(rowOf(img, x, static_cast<int>(o.y) + 2, static_cast<int>(o.y + o.h) - 2, ink, 30),
                o.yAt(0.5 * (frame - 1) / 20), 1.5)
        << "frame " << frame;
  }
}

// More than kMaxListedKeys keys: the key colours run along one colour map by frame, shown by a
// colour bar from the first key's frame (bottom, keyColor(0)) to the last's (top, keyColor(1)).
TEST(CurvePlot, ManyKeysGetAColourBar) {
  const Animation few = oneChannel("Tx(u)", keysText(static_cast<int>(kMaxListedKeys)));
  const LegendLayout list = layoutCurvePlot(few, PlotOptions{}).panels[0].legend;
  EXPECT_EQ(list.style, LegendStyle::List);
  EXPECT_EQ(list.entries.size(), kMaxListedKeys);

  const Animation many = oneChannel("Tx(u)", keysText(12, 5));  // frames 5..16
  const PlotLayout layout = layoutCurvePlot(many, PlotOptions{});
  const LegendLayout& bar = layout.panels[0].legend;
  ASSERT_EQ(bar.style, LegendStyle::ColorBar);
  EXPECT_EQ(bar.frame_lo, 5);
  EXPECT_EQ(bar.frame_hi, 16);
  EXPECT_DOUBLE_EQ(bar.barY(5), bar.bar.bottom());
  EXPECT_DOUBLE_EQ(bar.barY(16), bar.bar.y);
  EXPECT_LE(bar.entries.size(), 2u) << "no line per key";
  EXPECT_NE(std::find(bar.bar_labels.begin(), bar.bar_labels.end(), 5.0), bar.bar_labels.end());
  EXPECT_NE(std::find(bar.bar_labels.begin(), bar.bar_labels.end(), 16.0), bar.bar_labels.end());
  EXPECT_GT(bar.bar.h, 100);
  const Image img = test::readPng(renderCurvePlot(many, PlotOptions{}, PictureFormat::Png));
  const int x = static_cast<int>(bar.bar.x + bar.bar.w / 2);
  EXPECT_TRUE(near(img.at(x, static_cast<int>(bar.bar.bottom()) - 1), keyColor(0), 6));
  EXPECT_TRUE(near(img.at(x, static_cast<int>(bar.bar.y) + 1), keyColor(1), 6));
  EXPECT_TRUE(near(img.at(x, static_cast<int>(bar.bar.y + bar.bar.h / 2)), keyColor(0.5), 6));
  // The seventh key (frame 11, value 6) has the colour of its place on the bar.
  const PanelLayout& p = layout.panels[0];
  EXPECT_NEAR(rowOf(img, static_cast<int>(p.x + p.w / 2), static_cast<int>(p.y),
                    static_cast<int>(p.y + p.h), keyColor(6.0 / 11), 6),
              p.yAt(6), 1.5);
}

// The same input makes the same bytes, in every format (the pictures are golden-file material).
TEST(CurvePlot, SameInputSameBytes) {
  const Animation anim = loadAnimation(test::testdata("anim/taper_twist.json"));
  PlotOptions options;
  options.frames = {12, 24, 36};
  for (const PictureFormat f : {PictureFormat::Png, PictureFormat::Svg, PictureFormat::Pdf}) {
    const std::string a = renderCurvePlot(anim, options, f);
    const std::string b = renderCurvePlot(anim, options, f);
    EXPECT_FALSE(a.empty());
    EXPECT_TRUE(a == b) << "format " << static_cast<int>(f);
  }
}

TEST(CurvePlot, KeyColoursRunFromFirstToLast) {
  const Rgb a = keyColor(0), b = keyColor(1), m = keyColor(0.5);
  EXPECT_GT(a.b, a.r);  // dark blue
  EXPECT_GT(b.r, b.b);  // orange
  EXPECT_NE(m.r, a.r);
  EXPECT_EQ(keyColor(-1).r, a.r);
  EXPECT_EQ(keyColor(2).r, b.r);
}

}  // namespace
}  // namespace fcd
