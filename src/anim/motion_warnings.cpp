#include "anim/motion_warnings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace fcd {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string number(double v) {
  std::ostringstream out;
  out.precision(15);
  out << v;
  return out.str();
}

std::string label(const DeformerSpec& d, const Channel& c) {
  std::string s = d.name.empty() ? "" : "deformer \"" + d.name + "\": ";
  s += "channel " + c.target.name();
  if (!c.name.empty()) s += " (\"" + c.name + "\")";
  return s;
}

bool allEqual(const FactorCurve& c, double v) {
  return std::all_of(c.values().begin(), c.values().end(), [&](double x) { return x == v; });
}

bool keysAll(const Channel& c, double v) {
  return std::all_of(c.keys.begin(), c.keys.end(),
                     [&](const Key& k) { return allEqual(k.curve, v); });
}

// |v| is a multiple of π/8 when both are rounded to four decimals (3.1416, 1.5708, 0.7854).
bool looksLikeRadians(double v) {
  if (!(std::fabs(v) <= 8 * kPi)) return false;
  const double n = std::round(v / (kPi / 8));
  return std::round(v * 1e4) == std::round(n * (kPi / 8) * 1e4);
}

// Why the channel's value is its neutral one (0 for T, R, B; 1 for S and M) at every s and t,
// or "" when it may not be.
std::string noEffect(const Channel& c) {
  const Op op = c.target.op;
  const bool zero_time = c.time_curve && allEqual(*c.time_curve, 0.0);
  const bool unit_time = !c.time_curve || allEqual(*c.time_curve, 1.0);
  if (op == Op::Translate || op == Op::Rotate || op == Op::Bend || c.scales_change) {
    if (c.amplitude == 0.0) return "its amplitude is 0";
    if (zero_time) return "its time curve is 0 throughout";
    if (!c.scales_change && keysAll(c, 0.0)) return "every key curve is 0";
    if (c.scales_change && keysAll(c, 1.0)) return "every key curve is 1";
    return "";
  }
  // Version 1 S and the masks: the value is amplitude × keyed × time, neutral when it is 1.
  if (c.amplitude == 1.0 && unit_time && keysAll(c, 1.0)) return "every key curve is 1";
  return "";
}

}  // namespace

void warnAboutMotion(const Animation& anim, double first, double last, Diagnostics& diag) {
  for (const DeformerSpec& d : anim.deformers)
    for (const Channel& c : d.channels) {
      const std::string who = label(d, c);
      int outside = 0;
      double first_outside = 0;
      for (const Key& k : c.keys)
        if (k.frame < first || k.frame > last) {
          if (outside++ == 0) first_outside = k.frame;
        }
      if (outside > 0)
        diag.warn(who + ": the key at frame " + number(first_outside) +
                  (outside > 1 ? " (and " + std::to_string(outside - 1) + " more)" : "") +
                  " lies outside the output frames " + number(first) + "-" + number(last) +
                  ", which never reach it");
      const bool angle = c.target.op == Op::Rotate || c.target.op == Op::Bend;
      if (angle && !d.radians) {
        bool all = true, nonzero = false;
        double shown = 0;
        for (const Key& k : c.keys)
          for (const double v : k.curve.values()) {
            all = all && looksLikeRadians(v);
            if (v != 0.0 && !nonzero) {
              nonzero = true;
              shown = v;
            }
          }
        if (all && nonzero) {
          char text[32];
          std::snprintf(text, sizeof text, "%.4f", shown);
          diag.warn(who + ": its values look like radians (" + text +
                    " is a multiple of pi/8) but angle_unit is degrees; write degrees or set "
                    "\"angle_unit\": \"radians\"");
        }
      }
      const std::string why = noEffect(c);
      if (!why.empty()) diag.warn(who + ": can have no effect (" + why + ")");
    }
}

}  // namespace fcd
