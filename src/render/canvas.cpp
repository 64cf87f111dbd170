#include "render/canvas.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <charconv>
#include <filesystem>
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

}  // namespace fcd
