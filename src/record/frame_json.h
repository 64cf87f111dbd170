// A frame number in a manifest or journal: a whole frame as a JSON integer (the bytes of every
// record written before subframes), a subframe as a JSON number that reads back to the bit.
#pragma once

#include <nlohmann/json.hpp>

#include "core/frame_number.h"

namespace fcd {

inline nlohmann::json frameJson(double frame) {
  if (isWholeFrame(frame) && frame == static_cast<double>(frameMillis(frame) / 1000))
    return frameMillis(frame) / 1000;
  return frame;
}

// Throws nlohmann::json::exception when |j| is not a number.
inline double frameFromJson(const nlohmann::json& j) {
  if (!j.is_number()) throw nlohmann::json::type_error::create(302, "frame is not a number", &j);
  return j.get<double>();
}

}  // namespace fcd
