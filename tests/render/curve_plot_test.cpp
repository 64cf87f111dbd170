#include "render/curve_plot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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
  ASSERT_EQ(panels.size(), anim.channels.size());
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
  const FactorCurve& curve = anim.channels[0].keys[0].curve;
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
