#include "render/picture_read.h"

#include <cairo.h>
#include <expat.h>

#include <cstdio>
#include <cstring>
#include <sstream>

namespace fcd::test {

namespace {

struct PngSource {
  const std::string* bytes;
  size_t pos = 0;
};

cairo_status_t readBytes(void* closure, unsigned char* data, unsigned int length) {
  auto* src = static_cast<PngSource*>(closure);
  if (src->pos + length > src->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, src->bytes->data() + src->pos, length);
  src->pos += length;
  return CAIRO_STATUS_SUCCESS;
}

void startElement(void* user, const XML_Char* name, const XML_Char** attrs) {
  auto* out = static_cast<std::vector<XmlElement>*>(user);
  XmlElement e;
  e.name = name;
  for (int i = 0; attrs[i]; i += 2) e.attributes[attrs[i]] = attrs[i + 1];
  out->push_back(std::move(e));
}

void endElement(void*, const XML_Char*) {}

}  // namespace

Pixel Image::at(int x, int y) const {
  const std::uint32_t v =
      argb[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
  return {static_cast<int>((v >> 16) & 255), static_cast<int>((v >> 8) & 255),
          static_cast<int>(v & 255), static_cast<int>(v >> 24)};
}

Image readPng(const std::string& png) {
  PngSource src{&png};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(readBytes, &src);
  Image img;
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_t* rgb = cairo_image_surface_create(
        CAIRO_FORMAT_ARGB32, cairo_image_surface_get_width(s), cairo_image_surface_get_height(s));
    cairo_t* cr = cairo_create(rgb);
    cairo_set_source_surface(cr, s, 0, 0);
    cairo_paint(cr);
    cairo_destroy(cr);
    cairo_surface_flush(rgb);
    img.width = cairo_image_surface_get_width(rgb);
    img.height = cairo_image_surface_get_height(rgb);
    const int stride = cairo_image_surface_get_stride(rgb);
    const unsigned char* data = cairo_image_surface_get_data(rgb);
    img.argb.resize(static_cast<size_t>(img.width) * static_cast<size_t>(img.height));
    for (int y = 0; y < img.height; ++y)
      std::memcpy(&img.argb[static_cast<size_t>(y) * static_cast<size_t>(img.width)],
                  data + static_cast<ptrdiff_t>(y) * stride, static_cast<size_t>(img.width) * 4);
    cairo_surface_destroy(rgb);
  }
  cairo_surface_destroy(s);
  return img;
}

std::vector<XmlElement> parseXml(const std::string& xml, std::string& error) {
  std::vector<XmlElement> out;
  XML_Parser p = XML_ParserCreate(nullptr);
  XML_SetUserData(p, &out);
  XML_SetElementHandler(p, startElement, endElement);
  if (XML_Parse(p, xml.data(), static_cast<int>(xml.size()), 1) == XML_STATUS_ERROR) {
    error = std::string(XML_ErrorString(XML_GetErrorCode(p))) + " at line " +
            std::to_string(XML_GetCurrentLineNumber(p));
  }
  XML_ParserFree(p);
  return out;
}

bool svgFill(const XmlElement& e, double rgb[3]) {
  std::string fill;
  if (auto it = e.attributes.find("style"); it != e.attributes.end()) {
    const size_t at = it->second.find("fill:");
    if (at != std::string::npos) fill = it->second.substr(at + 5);
  }
  if (fill.empty()) {
    if (auto it = e.attributes.find("fill"); it != e.attributes.end()) fill = it->second;
  }
  if (std::sscanf(fill.c_str(), "rgb(%lf%%,%lf%%,%lf%%)", &rgb[0], &rgb[1], &rgb[2]) == 3) {
    for (int i = 0; i < 3; ++i) rgb[i] /= 100;
    return true;
  }
  unsigned r = 0, g = 0, b = 0;
  if (std::sscanf(fill.c_str(), "#%02x%02x%02x", &r, &g, &b) == 3) {
    rgb[0] = r / 255.0;
    rgb[1] = g / 255.0;
    rgb[2] = b / 255.0;
    return true;
  }
  return false;
}

bool svgPathBounds(const std::string& d, double& x0, double& y0, double& x1, double& y1) {
  std::string numbers = d;
  for (char& c : numbers)
    if (std::isalpha(static_cast<unsigned char>(c)) || c == ',') c = ' ';
  std::istringstream in(numbers);
  double x = 0, y = 0;
  bool any = false;
  while (in >> x >> y) {
    if (!any) {
      x0 = x1 = x;
      y0 = y1 = y;
      any = true;
    }
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  return any;
}

}  // namespace fcd::test
