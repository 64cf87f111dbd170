// `fcdeform preview`: a contact sheet of the deformed mesh at a few frames. Every cell uses
// the same camera and scale (fitted to the union of all the frames and the rest pose), the
// rest pose is drawn faintly behind the first cell, and the frame number sits under each cell,
// inside it (shrunk or shortened to fit). With show_domain each cell also shows the
// deformation's normalised domain: its box, its pivot and the axes u, v, w from the domain's
// minimum corner, so that what the coordinates mean on this mesh can be seen.
// The frames come from fcd::Deformer, the kernel `deform` writes with, and are drawn with
// cairo: each face a filled polygon, flat-shaded with a fixed light, painted back to front.
#pragma once

#include <array>

#include <string>
#include <vector>

#include "anim/animation.h"
#include "core/diagnostics.h"
#include "mesh/mesh.h"
#include "render/canvas.h"
#include "render/view.h"

namespace fcd {

struct PreviewOptions {
  std::vector<double> frames;  // empty: kPreviewDefaultFrames spread over the range
  View view = View::Front;
  int width = 0, height = 0;  // pixels; 0: kPreviewCellSize square per cell
  bool show_domain = false;   // draw the domain box, pivot and u, v, w axes
  int threads = 0;            // cells drawn at once; 0: one per core (at most 8)
};

inline constexpr int kPreviewCellSize = 400;
inline constexpr int kPreviewDefaultFrames = 4;
inline constexpr size_t kMaxPreviewFrames = 64;
inline constexpr double kPreviewLabelHeight = 30;  // the strip under each cell

// Deformed faces are this colour times the shade; the rest pose is grey (r = g = b).
inline constexpr Rgb kPreviewSurface{0.55, 0.68, 0.88};
inline constexpr double kPreviewRestAlpha = 0.3;

struct PreviewCell {
  double frame = 0;
  double x = 0, y = 0, w = 0, h = 0;  // the drawing area, above the label strip
  // The whole cell: the drawing area and its label strip.
  Rect bounds() const { return {x, y, w, h + kPreviewLabelHeight}; }
};

// A cell's label as drawn: its text (possibly shortened), font size and ink box.
struct PreviewLabel {
  std::string text;
  double size = 15;
  Rect box;
};

// Largest and smallest label font sizes tried, in pixels.
inline constexpr double kPreviewLabelFont = 15, kPreviewLabelMinFont = 8;

// The labels of |cells| (the first also names the grey rest pose while there is room): each
// centred in its cell's label strip and inside the cell, shrunk and then shortened to fit.
std::vector<PreviewLabel> layoutPreviewLabels(const std::vector<PreviewCell>& cells);

// The domain overlay's colours: the box and pivot, then the u, v and w axes.
inline constexpr Rgb kDomainBoxColor{0.90, 0.45, 0.00};
inline constexpr Rgb kDomainAxisColor[3] = {
    {0.85, 0.10, 0.10}, {0.10, 0.60, 0.10}, {0.10, 0.25, 0.90}};

struct PreviewLayout {
  int width = 0, height = 0;
  std::vector<PreviewCell> cells;  // one per frame, in order
  ViewBasis basis;
  double scale = 1;                  // pixels per world unit
  Vec2 center;                       // the view-plane point drawn at each cell's centre
  std::vector<PreviewLabel> labels;  // one per cell
  bool show_domain = false;
  // Each deformer's domain in world coordinates (filled with show_domain): the box's corners
  // (corner k is the maximum along axis a where bit a of k is set, so corner 0 is where
  // u = v = w = 0), the pivot, and whether each axis has extent.
  struct Domain {
    std::array<Vec3, 8> corners;
    Vec3 pivot;
    bool flat[3] = {false, false, false};
  };
  std::vector<Domain> domains;
  // Where world point |p| lands in cell |cell|, in pixels from the picture's top left.
  Vec2 toPixel(size_t cell, Vec3 p) const;
};

// The contact sheet as a file of |format|. |rest| must have passed checkMesh. Fills |layout|
// when it is not null. Throws fcd::Error: Usage for a size too small for the cells or too
// many frames, IoError when cairo fails.
std::string renderPreview(const Animation& anim, const Mesh& rest, const PreviewOptions& options,
                          PictureFormat format, Diagnostics& diag, PreviewLayout* layout = nullptr);

}  // namespace fcd
