// Reading pictures back for the render tests: PNGs through cairo's own PNG reader, SVGs
// through expat, so the checks do not trust the code that wrote them.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace fcd::test {

struct Pixel {
  int r = 0, g = 0, b = 0, a = 0;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint32_t> argb;  // premultiplied ARGB32, row-major
  Pixel at(int x, int y) const;
};

// Decodes |png| (empty image when it is not a PNG).
Image readPng(const std::string& png);

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
};

// Every element of |xml| in document order; |error| is set when expat rejects the text.
std::vector<XmlElement> parseXml(const std::string& xml, std::string& error);

// The fill colour an SVG element's style (or fill attribute) gives, as 0..1 components;
// false when it has none in "rgb(r%, g%, b%)" or "#rrggbb" form.
bool svgFill(const XmlElement& e, double rgb[3]);

// The bounding box of the coordinates in an SVG path's "d" attribute (M/L/C/Z commands).
bool svgPathBounds(const std::string& d, double& x0, double& y0, double& x1, double& y1);

// Pixels matching |pred| inside the box [x0, x1) x [y0, y1): their bounding box, or false.
template <typename Pred>
bool pixelBounds(const Image& img, int x0, int y0, int x1, int y1, Pred pred, int box[4]) {
  bool any = false;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (!pred(img.at(x, y))) continue;
      if (!any) {
        box[0] = box[2] = x;
        box[1] = box[3] = y;
        any = true;
      }
      box[0] = std::min(box[0], x);
      box[1] = std::min(box[1], y);
      box[2] = std::max(box[2], x);
      box[3] = std::max(box[3], y);
    }
  }
  return any;
}

}  // namespace fcd::test
