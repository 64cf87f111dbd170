// The preview's cameras: orthographic views along the world axes (y up) and an isometric one.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/vec.h"

namespace fcd {

enum class View { Front, Side, Top, Iso };

// "front" looks along -z, "side" along -x (from +x), "top" along -y, "iso" along -(1, 1, 1).
std::optional<View> parseView(std::string_view name);
std::string viewName(View view);

// An orthonormal camera frame: screen x = dot(p, right), screen y (up) = dot(p, up),
// depth = dot(p, toward) (larger is nearer the viewer). right × up = toward.
struct ViewBasis {
  Vec3 right, up, toward;
  Vec3 apply(Vec3 p) const { return {dot(p, right), dot(p, up), dot(p, toward)}; }
};

ViewBasis viewBasis(View view);

}  // namespace fcd
