// Frame numbers are doubles so that subframes (1.25) can be asked for. A range's frame i is
// always computed as start + i * step, never accumulated, so every process of a job gets the
// same bits for the same frame. Names and records use a frame's thousandths (frameMillis): a
// frame must lie within 1e-9 of a multiple of 0.001.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace fcd {

// start + i * step: the one formula for a range's frames.
inline double frameAt(double start, double step, std::size_t i) {
  return start + static_cast<double>(i) * step;
}

// How many frames start + i * step there are that do not pass |end| by more than 1e-9 * step;
// 0 when end < start or the step is not positive.
std::size_t frameCountOf(double start, double end, double step);

// The frame in thousandths, rounded: the key for names, sorting and duplicates.
long long frameMillis(double frame);

// Whether |frame| lies within 1e-9 of a multiple of 0.001 (only such frames can be named).
bool onMilliGrid(double frame);

bool isWholeFrame(double frame);

// Whether any of |frames| is not a whole frame: then every name of the job has decimals.
bool anySubframe(const std::vector<double>& frames);

// For messages and ranges: "12", "-3", "1.25" (at most three decimals, trailing zeros off).
std::string frameText(double frame);

// For file names: "12" or, with |decimals|, "12.250" (always three decimals); the integer part
// zero-padded to |width| digits, a minus sign before the padding.
std::string frameName(double frame, int width, bool decimals);

}  // namespace fcd
