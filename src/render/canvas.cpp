#include "render/canvas.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <charconv>
#include <filesystem>
#include <map>
#include <memory>

#include "core/error.h"
#include "fsys/atomic_file.h"
#include "fsys/path.h"

namespace fcd {

namespace {

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    fail(ErrorKind::IoError, "", std::string(what) + ": " + cairo_status_to_string(status));
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

// cairo names an SVG's surfaces and images after process-wide counters ("surface184"), so the
// same picture drawn twice in one process would differ. Renumbers each "surfaceN" and "imageN"
// id (after `id="` or `#`) in order of first appearance, which depends only on the picture.
std::string stableSvgIds(const std::string& svg) {
  std::string out;
  out.reserve(svg.size());
  std::map<std::string, std::string> renamed;
  int next = 1;
  size_t i = 0;
  while (i < svg.size()) {
    const bool after_mark = i > 0 && (svg[i - 1] == '"' || svg[i - 1] == '#');
    size_t name_len = 0;
    if (after_mark && svg.compare(i, 7, "surface") == 0) name_len = 7;
    if (after_mark && svg.compare(i, 5, "image") == 0) name_len = 5;
    size_t end = i + name_len;
    while (name_len > 0 && end < svg.size() && svg[end] >= '0' && svg[end] <= '9') ++end;
    if (name_len == 0 || end == i + name_len) {
      out += svg[i++];
      continue;
    }
    const std::string id = svg.substr(i, end - i);
    auto it = renamed.find(id);
    if (it == renamed.end())
      it = renamed.emplace(id, svg.substr(i, name_len) + std::to_string(next++)).first;
    out += it->second;
    i = end;
  }
  return out;
}

}  // namespace

PictureFormat pictureFormatFor(const std::string& path) {
  const std::string ext = extensionOf(path);
  if (ext == "svg") return PictureFormat::Svg;
  if (ext == "png") return PictureFormat::Png;
  if (ext == "pdf") return PictureFormat::Pdf;
  fail(ErrorKind::Usage, path,
       "unknown picture format '." + ext + "' (use a .svg, .png or .pdf name)");
}

void checkPictureOutput(const std::string& path, bool overwrite,
                        const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const std::string& in : inputs) {
    if (fs::exists(path, ec) && fs::exists(in, ec) && fs::equivalent(path, in, ec))
      fail(ErrorKind::CannotCreate, path, "output would overwrite an input file");
  }
  if (!overwrite && fs::exists(fs::symlink_status(path, ec)))
    fail(ErrorKind::CannotCreate, path, "output exists (use --overwrite to replace it)");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    fail(ErrorKind::CannotCreate, path, "folder " + parent.string() + " does not exist");
}

std::string renderPicture(PictureFormat format, int width, int height,
                          const std::function<void(cairo_t*)>& draw) {
  std::string bytes;
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface;
  switch (format) {
    case PictureFormat::Png:
      surface.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
      break;
    case PictureFormat::Svg:
      surface.reset(cairo_svg_surface_create_for_stream(appendBytes, &bytes, width, height));
      break;
    case PictureFormat::Pdf:
      surface.reset(cairo_pdf_surface_create_for_stream(appendBytes, &bytes, width, height));
      // No creation date (cairo writes the current time by default), so that the same
      // picture is the same bytes; the entry is optional in PDF.
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, "");
      break;
  }
  check(cairo_surface_status(surface.get()), "cannot create the picture");
  {
    std::unique_ptr<cairo_t, ContextDeleter> cr(cairo_create(surface.get()));
    draw(cr.get());
    check(cairo_status(cr.get()), "cannot draw the picture");
  }
  if (format == PictureFormat::Png) {
    cairo_surface_flush(surface.get());
    check(cairo_surface_write_to_png_stream(surface.get(), appendBytes, &bytes),
          "cannot encode the PNG");
  } else {
    cairo_surface_finish(surface.get());  // vector surfaces write their stream here
    check(cairo_surface_status(surface.get()), "cannot encode the picture");
  }
  if (format == PictureFormat::Svg) return stableSvgIds(bytes);
  return bytes;
}

void writePicture(const std::string& path, std::string_view bytes) {
  writeFileAtomic(path, bytes);
}

void parsePictureSize(const std::string& text, int& width, int& height) {
  const auto bad = [&] {
    fail(ErrorKind::Usage, "--size " + text,
         "expected WIDTHxHEIGHT in pixels, each 1 to " + std::to_string(kMaxPictureSide));
  };
  const size_t x = text.find('x');
  if (x == std::string::npos) bad();
  int w = 0, h = 0;
  const char* end = text.data() + text.size();
  const auto rw = std::from_chars(text.data(), text.data() + x, w);
  const auto rh = std::from_chars(text.data() + x + 1, end, h);
  if (rw.ec != std::errc() || rw.ptr != text.data() + x || rh.ec != std::errc() || rh.ptr != end)
    bad();
  if (w < 1 || h < 1 || w > kMaxPictureSide || h > kMaxPictureSide) bad();
  width = w;
  height = h;
}

void drawText(cairo_t* cr, double x, double y, const std::string& text, double ax, double ay) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_move_to(cr, x - e.x_bearing - ax * e.width, y - e.y_bearing - ay * e.height);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
}

void useFont(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

TextMeasure::TextMeasure()
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1)), cr_(cairo_create(surface_)) {
  check(cairo_status(cr_), "cannot measure text");
}

TextMeasure::~TextMeasure() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

Rect TextMeasure::box(const std::string& text, double size, bool bold, double x, double y,
                      double ax, double ay) const {
  useFont(cr_, size, bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr_, text.c_str(), &e);
  return {x - ax * e.width, y - ay * e.height, e.width, e.height};
}

double TextMeasure::width(const std::string& text, double size, bool bold) const {
  return box(text, size, bold, 0, 0, 0, 0).w;
}

std::string TextMeasure::fit(std::string text, double width_limit, double size, bool bold) const {
  if (width(text, size, bold) <= width_limit) return text;
  while (!text.empty()) {
    // Drop one whole UTF-8 character: its continuation bytes, then its lead byte.
    while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80)
      text.pop_back();
    if (!text.empty()) text.pop_back();
    if (width(text + "...", size, bold) <= width_limit) break;
  }
  return text + "...";
}

}  // namespace fcd
