#include "render/view.h"

#include <cmath>

namespace fcd {

std::optional<View> parseView(std::string_view name) {
  if (name == "front") return View::Front;
  if (name == "side") return View::Side;
  if (name == "top") return View::Top;
  if (name == "iso") return View::Iso;
  return std::nullopt;
}

std::string viewName(View view) {
  switch (view) {
    case View::Front:
      return "front";
    case View::Side:
      return "side";
    case View::Top:
      return "top";
    case View::Iso:
      return "iso";
  }
  return "front";
}

ViewBasis viewBasis(View view) {
  switch (view) {
    case View::Front:
      return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    case View::Side:
      return {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}};
    case View::Top:
      return {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}};
    case View::Iso: {
      const double a = 1 / std::sqrt(2.0), b = 1 / std::sqrt(6.0), c = 1 / std::sqrt(3.0);
      return {{a, 0, -a}, {-b, 2 * b, -b}, {c, c, c}};
    }
  }
  return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
}

}  // namespace fcd
