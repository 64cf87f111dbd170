#include "anim/animation.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "anim/json_hints.h"
#include "anim/schema.h"
#include "core/error.h"
#include "core/file_read.h"

namespace fcd {

using nlohmann::json;

namespace {

// Semantic checks run after the schema, so types are known; each error names its JSON pointer.
class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void error(const std::string& pointer, const std::string& message) const {
    fail(ErrorKind::DataInvalid, file_ + ": " + (pointer.empty() ? "/" : pointer), message);
  }

  double number(const json& j, const std::string& pointer) const {
    if (!j.is_number()) error(pointer, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) error(pointer, "number is not finite");
    if (std::fabs(v) > kMaxMagnitude)
      error(pointer, "number " + j.dump() + " is too large (the limit is 1e15 in magnitude)");
    return v;
  }

  int integer(const json& j, const std::string& pointer, long long lo, long long hi) const {
    if (!j.is_number_integer()) error(pointer, "expected an integer");
    const long long v = j.is_number_unsigned()
                            ? static_cast<long long>(std::min<std::uint64_t>(
                                  j.get<std::uint64_t>(), std::uint64_t{1} << 62))
                            : j.get<long long>();
    if (v < lo || v > hi)
      error(pointer, "value " + std::to_string(v) + " is outside " + std::to_string(lo) + ".." +
                         std::to_string(hi));
    return static_cast<int>(v);
  }

  Vec3 vec3(const json& j, const std::string& pointer) const {
    if (!j.is_array() || j.size() != 3) error(pointer, "expected an array of 3 numbers");
    return {number(j[0], pointer + "/0"), number(j[1], pointer + "/1"),
            number(j[2], pointer + "/2")};
  }

  std::vector<double> numbers(const json& j, const std::string& pointer) const {
    if (!j.is_array()) error(pointer, "expected an array of numbers");
    if (j.size() > kMaxControlPoints)
      error(pointer, std::to_string(j.size()) + " entries exceed the limit of " +
                         std::to_string(kMaxControlPoints));
    std::vector<double> out;
    out.reserve(j.size());
    for (size_t i = 0; i < j.size(); ++i)
      out.push_back(number(j[i], pointer + "/" + std::to_string(i)));
    return out;
  }

  FactorCurve curve(const json& j, const std::string& pointer) const {
    CurveSpec spec;
    if (j.contains("degree")) spec.degree = integer(j["degree"], pointer + "/degree", 1, 5);
    const bool has_values = j.contains("values"), has_points = j.contains("points");
    if (has_values == has_points)
      error(pointer, "a curve needs exactly one of \"values\" or \"points\"");
    if (has_values) {
      spec.values = numbers(j["values"], pointer + "/values");
    } else {
      const json& pts = j["points"];
      if (pts.size() > kMaxControlPoints)
        error(pointer + "/points", std::to_string(pts.size()) + " points exceed the limit of " +
                                       std::to_string(kMaxControlPoints));
      for (size_t i = 0; i < pts.size(); ++i) {
        const std::string at = pointer + "/points/" + std::to_string(i);
        if (!pts[i].is_array() || pts[i].size() != 2) error(at, "expected a pair [s, f]");
        spec.abscissas.push_back(number(pts[i][0], at + "/0"));
        spec.values.push_back(number(pts[i][1], at + "/1"));
      }
    }
    if (j.contains("weights")) spec.weights = numbers(j["weights"], pointer + "/weights");
    if (j.contains("knots")) spec.knots = numbers(j["knots"], pointer + "/knots");
    return FactorCurve::build(spec, file_ + ": " + pointer);
  }

  Channel channel(const json& j, const std::string& pointer, const FrameRange& range) const {
    Channel c;
    const auto target = parseTarget(j["target"].get<std::string>());
    if (!target) error(pointer + "/target", "unknown target (expected e.g. \"Rz(w)\")");
    c.target = *target;
    if (j.contains("name")) c.name = j["name"].get<std::string>();
    if (j.contains("interpolation"))
      c.interpolation = j["interpolation"] == "step" ? Interpolation::Step : Interpolation::Linear;
    if (j.contains("amplitude")) c.amplitude = number(j["amplitude"], pointer + "/amplitude");
    if (j.contains("time_curve")) {
      c.time_curve = curve(j["time_curve"], pointer + "/time_curve");
      (void)range;
    }
    const json& keys = j["keys"];
    if (keys.empty()) error(pointer + "/keys", "a channel needs at least one key");
    if (keys.size() > kMaxKeysPerChannel)
      error(pointer + "/keys", std::to_string(keys.size()) + " keys exceed the limit of " +
                                   std::to_string(kMaxKeysPerChannel));
    for (size_t i = 0; i < keys.size(); ++i) {
      const std::string at = pointer + "/keys/" + std::to_string(i);
      Key k;
      k.frame = number(keys[i]["frame"], at + "/frame");
      if (!c.keys.empty() && !(k.frame > c.keys.back().frame))
        error(at + "/frame", "key frames must increase strictly");
      k.curve = curve(keys[i]["curve"], at + "/curve");
      c.keys.push_back(std::move(k));
    }
    return c;
  }

  Animation animation(const json& doc) const {
    Animation a;
    if (doc.contains("name")) a.name = doc["name"].get<std::string>();
    const json& fr = doc["frames"];
    const int limit = kMaxFrameNumber;
    a.frames.start = integer(fr["start"], "/frames/start", -limit, limit);
    a.frames.end = integer(fr["end"], "/frames/end", -limit, limit);
    if (fr.contains("step")) a.frames.step = integer(fr["step"], "/frames/step", 1, limit);
    if (a.frames.end < a.frames.start) error("/frames/end", "end comes before start");
    const long long count =
        (static_cast<long long>(a.frames.end) - a.frames.start) / a.frames.step + 1;
    if (count > kMaxFramesPerRun)
      error("/frames", std::to_string(count) + " frames exceed the limit of " +
                           std::to_string(kMaxFramesPerRun));
    if (fr.contains("fps")) {
      a.fps = number(fr["fps"], "/frames/fps");
      if (!(a.fps > 0)) error("/frames/fps", "fps must be positive");
    }
    if (doc.contains("domain")) {
      Box d{vec3(doc["domain"]["min"], "/domain/min"), vec3(doc["domain"]["max"], "/domain/max")};
      for (int i = 0; i < 3; ++i)
        if (d.max[i] < d.min[i])
          error("/domain/max/" + std::to_string(i), "domain max is below its min");
        else if (d.max[i] > d.min[i] &&
                 d.max[i] - d.min[i] <
                     1e-9 * std::max({1.0, std::fabs(d.min[i]), std::fabs(d.max[i])}))
          error("/domain/max/" + std::to_string(i),
                "domain is too thin along this axis (make it flat, min = max, or wider)");
      a.domain = d;
    }
    if (doc.contains("pivot")) a.pivot = vec3(doc["pivot"], "/pivot");
    if (doc.contains("angle_unit")) a.radians = doc["angle_unit"] == "radians";
    if (doc.contains("rotation_order")) {
      const std::string order = doc["rotation_order"].get<std::string>();
      for (int i = 0; i < 3; ++i) a.rotation_order[i] = order.at(i) - 'x';
    }
    bool seen[kTargetCount] = {};
    const json& channels = doc["channels"];
    for (size_t i = 0; i < channels.size(); ++i) {
      const std::string at = "/channels/" + std::to_string(i);
      Channel c = channel(channels[i], at, a.frames);
      if (seen[c.target.index()])
        error(at + "/target", "target " + c.target.name() + " appears in more than one channel");
      seen[c.target.index()] = true;
      a.channels.push_back(std::move(c));
    }
    return a;
  }

 private:
  std::string file_;
};

std::pair<int, int> lineAndColumn(std::string_view text, size_t byte) {
  int line = 1, col = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

}  // namespace

Animation parseAnimation(std::string_view text, const std::string& file) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // nlohmann's byte is one past the offending character.
    const size_t at = e.byte > 0 ? e.byte - 1 : 0;
    const auto [line, col] = lineAndColumn(text, at);
    std::string what = e.what();
    const auto colon = what.find("syntax error");
    if (colon != std::string::npos) what = what.substr(colon);
    const std::string hint = jsonSyntaxHint(text, at, file);
    fail(ErrorKind::DataInvalid, file + ":" + std::to_string(line) + ":" + std::to_string(col),
         "invalid JSON: " + (hint.empty() ? what : hint));
  } catch (const json::exception& e) {
    // out_of_range 406: a number beyond double ("1e400"); nlohmann gives no position, so the
    // quoted token is looked up in the text.
    std::string what = e.what();
    const auto open = what.find('\''), close = what.rfind('\'');
    std::string where = file;
    if (open != std::string::npos && close > open + 1) {
      const size_t at = text.find(what.substr(open + 1, close - open - 1));
      if (at != std::string_view::npos) {
        const auto [line, col] = lineAndColumn(text, at);
        where += ":" + std::to_string(line) + ":" + std::to_string(col);
      }
    }
    const auto colon = what.find("] ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    fail(ErrorKind::DataInvalid, where, "invalid JSON: " + what);
  }
  validateAgainstSchema(doc, file);
  return Parser(file).animation(doc);
}

Animation loadAnimation(const std::string& path) {
  return parseAnimation(readFile(path, kMaxDescriptionBytes), path);
}

}  // namespace fcd
