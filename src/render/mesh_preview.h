// `fcdeform preview`: a contact sheet of the deformed mesh at a few frames. Every cell uses
// the same camera and scale (fitted to the union of all the frames and the rest pose), the
// rest pose is drawn faintly behind the first cell, and the frame number sits under each cell.
// The frames come from fcd::Deformer, the kernel `deform` writes with, and are drawn with
// cairo: each face a filled polygon, flat-shaded with a fixed light, painted back to front.
#pragma once

#include <string>
#include <vector>

#include "anim/animation.h"
#include "core/diagnostics.h"
#include "mesh/mesh.h"
#include "render/canvas.h"
#include "render/view.h"

namespace fcd {

struct PreviewOptions {
  std::vector<int> frames;  // empty: kPreviewDefaultFrames spread over the range
  View view = View::Front;
  int width = 0, height = 0;  // pixels; 0: kPreviewCellSize square per cell
};

inline constexpr int kPreviewCellSize = 400;
inline constexpr int kPreviewDefaultFrames = 4;
inline constexpr size_t kMaxPreviewFrames = 64;
inline constexpr double kPreviewLabelHeight = 30;  // the strip under each cell

// Deformed faces are this colour times the shade; the rest pose is grey (r = g = b).
inline constexpr Rgb kPreviewSurface{0.55, 0.68, 0.88};
inline constexpr double kPreviewRestAlpha = 0.3;

struct PreviewCell {
  int frame = 0;
  double x = 0, y = 0, w = 0, h = 0;  // the drawing area, above the label strip
};

struct PreviewLayout {
  int width = 0, height = 0;
  std::vector<PreviewCell> cells;  // one per frame, in order
  ViewBasis basis;
  double scale = 1;  // pixels per world unit
  Vec2 center;       // the view-plane point drawn at each cell's centre
  // Where world point |p| lands in cell |cell|, in pixels from the picture's top left.
  Vec2 toPixel(size_t cell, Vec3 p) const;
};

// The contact sheet as a file of |format|. |rest| must have passed checkMesh. Fills |layout|
// when it is not null. Throws fcd::Error: Usage for a size too small for the cells or too
// many frames, IoError when cairo fails.
std::string renderPreview(const Animation& anim, const Mesh& rest, const PreviewOptions& options,
                          PictureFormat format, Diagnostics& diag, PreviewLayout* layout = nullptr);

}  // namespace fcd
