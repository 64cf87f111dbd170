// Pictures drawn with cairo and written whole: the file format follows the output name's
// extension (.svg, .png, .pdf), the bytes are collected in memory through cairo's stream
// callbacks and then written atomically, so a failed run leaves no partial picture.
#pragma once

#include <cairo.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace fcd {

enum class PictureFormat { Svg, Png, Pdf };

// The format |path|'s extension names. Throws fcd::Error (Usage) naming |path| for any other.
PictureFormat pictureFormatFor(const std::string& path);

// Refuses (fcd::Error, CannotCreate) an output that exists unless |overwrite|, or that is one
// of |inputs|.
void checkPictureOutput(const std::string& path, bool overwrite,
                        const std::vector<std::string>& inputs);

// The largest picture side accepted, in pixels (cairo's own limit is 32767).
inline constexpr int kMaxPictureSide = 16384;

// Draws on a |width| x |height| surface of |format| (pixels; points for PDF, one per pixel)
// and returns the encoded file. Throws fcd::Error (IoError) when cairo reports a failure.
std::string renderPicture(PictureFormat format, int width, int height,
                          const std::function<void(cairo_t*)>& draw);

// Writes |bytes| to |path| atomically (see io/atomic_file.h).
void writePicture(const std::string& path, std::string_view bytes);

// Parses "WxH" (each 1..kMaxPictureSide). Throws fcd::Error (Usage) naming "--size".
void parsePictureSize(const std::string& text, int& width, int& height);

struct Rgb {
  double r = 0, g = 0, b = 0;
};
inline void setColor(cairo_t* cr, Rgb c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

// Text at (x, y): |ax| 0 left, 0.5 centred, 1 right of x; |ay| the same for top to bottom
// (by the text's ink extents). The font is the current one.
void drawText(cairo_t* cr, double x, double y, const std::string& text, double ax, double ay);

// Selects the sans-serif face at |size| pixels, |bold| or not.
void useFont(cairo_t* cr, double size, bool bold = false);

// A rectangle in pixels from the picture's top left.
struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
  double right() const { return x + w; }
  double bottom() const { return y + h; }
  // Whether this rectangle lies within |outer| (edges may touch).
  bool inside(const Rect& outer) const {
    return x >= outer.x && y >= outer.y && right() <= outer.right() && bottom() <= outer.bottom();
  }
};

// Measures text as drawText draws it, without a picture: layouts use it to make room for
// labels before anything is drawn. Throws fcd::Error (IoError) when cairo fails.
class TextMeasure {
 public:
  TextMeasure();
  ~TextMeasure();
  TextMeasure(const TextMeasure&) = delete;
  TextMeasure& operator=(const TextMeasure&) = delete;
  // The ink box of |text| at |size| pixels drawn by drawText at (x, y) with anchors ax, ay.
  Rect box(const std::string& text, double size, bool bold, double x, double y, double ax,
           double ay) const;
  double width(const std::string& text, double size, bool bold = false) const;
  // |text| shortened with "..." so that its ink is at most |width| pixels wide.
  std::string fit(std::string text, double width, double size, bool bold = false) const;

 private:
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

}  // namespace fcd
