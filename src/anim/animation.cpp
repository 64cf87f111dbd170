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

  Channel channel(const json& j, const std::string& pointer, int version) const {
    Channel c;
    const auto target = parseTarget(j["target"].get<std::string>());
    if (!target) error(pointer + "/target", "unknown target (expected e.g. \"Rz(w)\")");
    c.target = *target;
    if (j.contains("name")) c.name = j["name"].get<std::string>();
    if (j.contains("interpolation")) {
      const std::string mode = j["interpolation"].get<std::string>();
      c.interpolation = mode == "step"     ? Interpolation::Step
                        : mode == "smooth" ? Interpolation::Smooth
                                           : Interpolation::Linear;
      if (c.interpolation == Interpolation::Smooth && version < 2)
        error(pointer + "/interpolation",
              "\"smooth\" needs \"version\": 2 (smooth keys are new in version 2)");
    }
    if (j.contains("amplitude")) c.amplitude = number(j["amplitude"], pointer + "/amplitude");
    if (j.contains("time_curve")) c.time_curve = curve(j["time_curve"], pointer + "/time_curve");
    for (const char* key : {"offset", "extend"})
      if (j.contains(key) && version < 2)
        error(pointer + "/" + key, "\"" + std::string(key) + "\" needs \"version\": 2 (" +
                                       "travelling curves are new in version 2)");
    if (j.contains("offset")) c.offset = curve(j["offset"], pointer + "/offset");
    if (j.contains("extend")) {
      const std::string mode = j["extend"].get<std::string>();
      c.extend = mode == "repeat"   ? Extend::Repeat
                 : mode == "mirror" ? Extend::Mirror
                                    : Extend::Hold;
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

  // A frame number or step: an integer as before, or any number (subframes) within the limits.
  double frameValue(const json& j, const std::string& pointer, long long lo, long long hi) const {
    if (j.is_number_integer()) return integer(j, pointer, lo, hi);
    const double v = number(j, pointer);
    if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
      error(pointer,
            "value " + j.dump() + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
    return v;
  }

  FrameRange frames(const json& fr) const {
    FrameRange f;
    const int limit = kMaxFrameNumber;
    f.start = frameValue(fr["start"], "/frames/start", -limit, limit);
    f.end = frameValue(fr["end"], "/frames/end", -limit, limit);
    if (fr.contains("step")) {
      const json& st = fr["step"];
      f.step = frameValue(st, "/frames/step", st.is_number_integer() ? 1 : 0, limit);
      if (!(f.step > 0)) error("/frames/step", "the step must be positive");
    }
    if (f.end < f.start) error("/frames/end", "end comes before start");
    const double count = std::floor((f.end - f.start) / f.step + 1e-9) + 1;
    if (count > static_cast<double>(kMaxFramesPerRun))
      error("/frames", std::to_string(static_cast<long long>(count)) +
                           " frames exceed the limit of " + std::to_string(kMaxFramesPerRun));
    for (std::size_t i = 0; i < f.count(); ++i)
      if (!onMilliGrid(f.at(i)))
        error("/frames", "frame " + json(f.at(i)).dump() +
                             " is not a multiple of 0.001 (file names carry three decimals)");
    return f;
  }

  Box domain(const json& j, const std::string& pointer) const {
    Box d{vec3(j["min"], pointer + "/min"), vec3(j["max"], pointer + "/max")};
    for (int i = 0; i < 3; ++i)
      if (d.max[i] < d.min[i])
        error(pointer + "/max/" + std::to_string(i), "domain max is below its min");
      else if (d.max[i] > d.min[i] &&
               d.max[i] - d.min[i] <
                   1e-9 * std::max({1.0, std::fabs(d.min[i]), std::fabs(d.max[i])}))
        error(pointer + "/max/" + std::to_string(i),
              "domain is too thin along this axis (make it flat, min = max, or wider)");
    return d;
  }

  static std::array<int, 3> order(const json& j) {
    const std::string text = j.get<std::string>();
    return {text.at(0) - 'x', text.at(1) - 'x', text.at(2) - 'x'};
  }

  // The keys of a deformer, at the top level of a description or in "deformers".
  static constexpr const char* kDeformerKeys[] = {"domain", "pivot", "angle_unit", "rotation_order",
                                                  "space",  "up",    "channels",   "lattice"};
  static constexpr const char* kVersion2Keys[] = {"deformers", "space", "up", "lattice"};

  // A deformer's "lattice" at |at|. Sizes are checked before anything is allocated.
  LatticeSpec lattice(const json& j, const std::string& at) const {
    LatticeSpec s;
    const json& pts = j["points"];
    for (int a = 0; a < 3; ++a) {
      const std::string p = at + "/points/" + std::to_string(a);
      const double v = number(pts[a], p);
      if (v != std::floor(v)) error(p, "expected an integer");
      if (v < 2)
        error(p, "a lattice needs at least 2 points in each direction, not " + pts[a].dump());
      if (v > kMaxLatticePointsPerAxis)
        error(p, pts[a].dump() + " points exceed the limit of " +
                     std::to_string(kMaxLatticePointsPerAxis) + " per direction");
      s.points[a] = static_cast<int>(v);
    }
    const std::size_t count = s.count();
    if (count > kMaxLatticePoints)
      error(at + "/points", std::to_string(count) + " control points exceed the limit of " +
                                std::to_string(kMaxLatticePoints));
    if (j.contains("interpolation")) {
      const std::string kind = j["interpolation"].get<std::string>();
      s.interpolation = kind == "bspline"  ? LatticeInterpolation::BSpline
                        : kind == "linear" ? LatticeInterpolation::Linear
                                           : LatticeInterpolation::Bernstein;
    }
    if (j.contains("blend"))
      s.blend = j["blend"] == "step"     ? LatticeBlend::Step
                : j["blend"] == "smooth" ? LatticeBlend::Smooth
                                         : LatticeBlend::Linear;
    if (!j.contains("keys")) return s;
    const json& keys = j["keys"];
    if (keys.size() > kMaxKeysPerChannel)
      error(at + "/keys", std::to_string(keys.size()) + " keys exceed the limit of " +
                              std::to_string(kMaxKeysPerChannel));
    const std::string shape = std::to_string(s.points[0]) + "x" + std::to_string(s.points[1]) +
                              " × " + std::to_string(s.points[2]);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const std::string kat = at + "/keys/" + std::to_string(i);
      LatticeKey k;
      k.frame = number(keys[i]["frame"], kat + "/frame");
      if (!s.keys.empty() && !(k.frame > s.keys.back().frame))
        error(kat + "/frame", "key frames must increase strictly");
      const json& off = keys[i]["offsets"];
      if (off.size() != count)
        error(kat + "/offsets", "expected " + std::to_string(count) +
                                    " offsets (one per point of the " + shape +
                                    " lattice, i fastest), not " + std::to_string(off.size()));
      k.offsets.reserve(count);
      for (std::size_t c = 0; c < count; ++c)
        k.offsets.push_back(vec3(off[c], kat + "/offsets/" + std::to_string(c)));
      s.keys.push_back(std::move(k));
    }
    return s;
  }

  // One deformer's fields from |j| (the document itself, or an entry of "deformers"), whose
  // JSON pointer is |at| ("" for the top level).
  DeformerSpec deformer(const json& j, const std::string& at, int version) const {
    DeformerSpec d;
    if (j.contains("name") && !at.empty()) d.name = j["name"].get<std::string>();
    if (j.contains("domain")) {
      if (j["domain"].is_string()) {
        if (version < 2) error(at + "/domain", "\"domain\": \"input\" needs \"version\": 2");
        d.domain_from_input = true;
      } else {
        d.domain = domain(j["domain"], at + "/domain");
      }
    }
    if (j.contains("pivot")) d.pivot = vec3(j["pivot"], at + "/pivot");
    if (j.contains("angle_unit")) d.radians = j["angle_unit"] == "radians";
    if (j.contains("rotation_order")) d.rotation_order = order(j["rotation_order"]);
    if (j.contains("space") && j.contains("up"))
      error(at + "/up", "a deformer has \"space\" or its shorthand \"up\", not both");
    if (j.contains("space")) {
      const json& sp = j["space"];
      const Vec3 origin =
          sp.contains("origin") ? vec3(sp["origin"], at + "/space/origin") : Vec3{0, 0, 0};
      const Vec3 angles =
          sp.contains("rotation") ? vec3(sp["rotation"], at + "/space/rotation") : Vec3{0, 0, 0};
      const std::array<int, 3> ord =
          sp.contains("rotation_order") ? order(sp["rotation_order"]) : std::array{0, 1, 2};
      d.space = makeSpace(origin, angles, ord, d.radians);
    } else if (j.contains("up")) {
      // Local w along the world's up axis, in degrees whatever angle_unit says.
      const std::string up = j["up"].get<std::string>();
      const Vec3 angles = up == "y" ? Vec3{-90, 0, 0} : up == "x" ? Vec3{0, 90, 0} : Vec3{0, 0, 0};
      d.space = makeSpace({0, 0, 0}, angles, {0, 1, 2}, false);
    }
    if (j.contains("lattice")) {
      if (version < 2)
        error(at + "/lattice", "\"lattice\" needs \"version\": 2 (lattices are new in version 2)");
      d.lattice = lattice(j["lattice"], at + "/lattice");
    }
    bool seen[kAnyTargetCount] = {};
    std::string bend;  // the bend target already seen
    const json& channels = j["channels"];
    for (size_t i = 0; i < channels.size(); ++i) {
      const std::string cat = at + "/channels/" + std::to_string(i);
      Channel c = channel(channels[i], cat, version);
      // Version 2 scales an S channel's change, so that a time value of 0 is no deformation.
      c.scales_change = version >= 2 && c.target.op == Op::Scale;
      if (!c.target.isFactor() && version < 2)
        error(cat + "/target", "target " + c.target.name() + " needs \"version\": 2 (" +
                                   (c.target.op == Op::Bend ? "bends" : "masks") +
                                   " are new in version 2)");
      if (seen[c.target.index()])
        error(cat + "/target", "target " + c.target.name() + " appears in more than one channel");
      seen[c.target.index()] = true;
      if (c.target.op == Op::Bend) {
        if (!bend.empty())
          error(cat + "/target", "a deformer has at most one bend (" + bend +
                                     " is already here); stack another deformer for a second");
        bend = c.target.name();
      }
      d.channels.push_back(std::move(c));
    }
    return d;
  }

  Animation animation(const json& doc) const {
    Animation a;
    a.version = static_cast<int>(doc["version"].get<double>());
    if (doc.contains("name")) a.name = doc["name"].get<std::string>();
    a.frames = frames(doc["frames"]);
    if (doc["frames"].contains("fps")) {
      a.fps = number(doc["frames"]["fps"], "/frames/fps");
      if (!(a.fps > 0)) error("/frames/fps", "fps must be positive");
    }
    if (a.version < 2)
      for (const char* key : kVersion2Keys)
        if (doc.contains(key))
          error(std::string("/") + key,
                "\"" + std::string(key) + "\" needs \"version\": 2 (this file says version 1)");
    if (!doc.contains("deformers")) {
      if (!doc.contains("channels"))
        error("/", std::string("missing \"channels\" (required here: \"version\", \"frames\", ") +
                       "\"channels\"" + (a.version >= 2 ? ", or \"deformers\" instead" : "") + ")");
      a.deformers.push_back(deformer(doc, "", a.version));
      return a;
    }
    for (const char* key : kDeformerKeys)
      if (doc.contains(key))
        error(std::string("/") + key, "\"" + std::string(key) +
                                          "\" belongs inside a deformer when the file has "
                                          "\"deformers\"; move it into one of them");
    const json& list = doc["deformers"];
    if (list.empty()) error("/deformers", "\"deformers\" needs at least one deformer");
    if (list.size() > kMaxDeformers)
      error("/deformers", std::to_string(list.size()) + " deformers exceed the limit of " +
                              std::to_string(kMaxDeformers));
    for (size_t i = 0; i < list.size(); ++i)
      a.deformers.push_back(deformer(list[i], "/deformers/" + std::to_string(i), a.version));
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
