// The description parser: JSON syntax errors at file:line:col, schema and semantic errors at a
// JSON pointer, unknown keys rejected, defaults, and every shipped example accepted.
#include "anim/animation.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "anim/schema.h"
#include "core/error.h"
#include "support/golden.h"

namespace fcd {
namespace {

using nlohmann::json;

Error parseError(const std::string& text) {
  try {
    parseAnimation(text, "a.json");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "accepted: " << text;
  return Error(ErrorKind::Usage, "", "");
}

// A valid description with one Rz(w) channel, to be broken by the tests.
json base() {
  return json::parse(R"j({
    "version": 1,
    "frames": {"start": 1, "end": 48},
    "channels": [
      {"target": "Rz(w)", "keys": [
        {"frame": 1, "curve": {"degree": 1, "values": [0, 0]}},
        {"frame": 48, "curve": {"degree": 1, "values": [0, 90]}}]}
    ]})j");
}

Error errorOf(const json& doc) {
  return parseError(doc.dump(2));
}

TEST(Animation, JsonSyntaxErrorNamesLineAndColumn) {
  const Error e = parseError("{\n  \"version\": 1,\n  \"frames\": ]\n}\n");
  EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
  EXPECT_EQ(e.where(), "a.json:3:13");
  EXPECT_NE(std::string(e.what()).find("invalid JSON"), std::string::npos);
  // A missing comma: nlohmann reports the last character of the token that follows.
  EXPECT_EQ(parseError("{\"version\": 1\n \"frames\": {}}").where(), "a.json:2:9");
  EXPECT_EQ(parseError("{\r\n\t\"version\": 1,,\n}").where(), "a.json:2:15");
  EXPECT_EQ(parseError("").where().substr(0, 7), "a.json:");
}

TEST(Animation, SchemaErrorsNameTheJsonPointer) {
  json d = base();
  d["version"] = 3;
  EXPECT_EQ(errorOf(d).where(), "a.json: /version");
  d = base();
  d["channels"][0]["keys"][1]["curve"]["degree"] = 7;
  EXPECT_EQ(errorOf(d).where(), "a.json: /channels/0/keys/1/curve/degree");
  d = base();
  d["channels"][0]["target"] = "Qx(u)";
  EXPECT_EQ(errorOf(d).where(), "a.json: /channels/0/target");
  d = base();
  d["channels"][0]["keys"][0]["frame"] = "one";
  EXPECT_EQ(errorOf(d).where(), "a.json: /channels/0/keys/0/frame");
  d = base();
  d["frames"]["step"] = 0;
  EXPECT_EQ(errorOf(d).where(), "a.json: /frames/step");
  d = base();
  d["channels"][0]["keys"] = json::array();
  EXPECT_EQ(errorOf(d).where(), "a.json: /channels/0/keys");
  d = base();
  d.erase("frames");
  EXPECT_EQ(errorOf(d).kind(), ErrorKind::DataInvalid);
}

TEST(Animation, UnknownKeysAreRejected) {
  json d = base();
  d["colour"] = "red";
  Error e = errorOf(d);
  EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
  EXPECT_EQ(e.where(), "a.json: /");
  d = base();
  d["channels"][0]["keys"][0]["frmae"] = 3;
  EXPECT_EQ(errorOf(d).where(), "a.json: /channels/0/keys/0");
  d = base();
  d["channels"][0]["keys"][0]["curve"]["weight"] = json::array({1, 1});
  EXPECT_EQ(errorOf(d).where().rfind("a.json: /channels/0/keys/0/curve", 0), 0u)
      << errorOf(d).what();
  d = base();
  d["frames"]["rate"] = 25;
  EXPECT_EQ(errorOf(d).where(), "a.json: /frames");
}

TEST(Animation, SemanticErrorsNameTheJsonPointer) {
  json d = base();
  d["channels"].push_back(d["channels"][0]);
  Error e = errorOf(d);
  EXPECT_EQ(e.where(), "a.json: /channels/1/target");
  EXPECT_NE(std::string(e.what()).find("Rz(w)"), std::string::npos);

  d = base();
  d["channels"][0]["keys"][1]["frame"] = 1;
  EXPECT_EQ(errorOf(d).where(), "a.json: /channels/0/keys/1/frame");
  d["channels"][0]["keys"][1]["frame"] = 0.5;
  EXPECT_EQ(errorOf(d).where(), "a.json: /channels/0/keys/1/frame");

  d = base();
  d["channels"][0]["keys"][1]["curve"] =
      json::parse(R"j({"degree": 2, "points": [[0, 0], [0.5, 1], [0.4, 2], [1, 3]]})j");
  EXPECT_EQ(errorOf(d).where(), "a.json: /channels/0/keys/1/curve/points/2");

  d = base();
  d["channels"][0]["keys"][0]["curve"] =
      json::parse(R"j({"degree": 2, "values": [0, 1, 2, 3], "knots": [0, 0, 0, 0.7, 0.5, 1, 1]})j");
  EXPECT_EQ(errorOf(d).where(), "a.json: /channels/0/keys/0/curve/knots/4");

  d = base();
  d["channels"][0]["keys"][0]["curve"] = json::parse(R"j({"degree": 3, "values": [0, 1]})j");
  EXPECT_EQ(errorOf(d).where(), "a.json: /channels/0/keys/0/curve/values");

  d = base();
  d["frames"]["end"] = 0;
  EXPECT_EQ(errorOf(d).where(), "a.json: /frames/end");

  d = base();
  d["domain"] = json::parse(R"j({"min": [0, 0, 0], "max": [1, -1, 1]})j");
  EXPECT_EQ(errorOf(d).where(), "a.json: /domain/max/1");

  d = base();
  d["channels"][0]["time_curve"] = json::parse(R"j({"points": [[1, 0], [1, 1], [2, 2], [3, 1]]})j");
  EXPECT_EQ(errorOf(d).where(), "a.json: /channels/0/time_curve/points/1");
}

TEST(Animation, DefaultsAndFields) {
  const Animation a = parseAnimation(base().dump(), "a.json");
  EXPECT_EQ(a.frames, (FrameRange{1, 48, 1}));
  EXPECT_EQ(a.fps, 24.0);
  EXPECT_FALSE(a.deformers[0].domain.has_value());
  EXPECT_EQ(a.deformers[0].pivot, (Vec3{0.5, 0.5, 0.5}));
  EXPECT_FALSE(a.deformers[0].radians);
  EXPECT_EQ(a.deformers[0].rotation_order, (std::array<int, 3>{0, 1, 2}));
  ASSERT_EQ(a.deformers[0].channels.size(), 1u);
  const Channel& c = a.deformers[0].channels[0];
  EXPECT_EQ(c.target.name(), "Rz(w)");
  EXPECT_EQ(c.target.op, Op::Rotate);
  EXPECT_EQ(c.target.axis, 2);
  EXPECT_EQ(c.target.coord, 2);
  EXPECT_EQ(c.interpolation, Interpolation::Linear);
  EXPECT_EQ(c.amplitude, 1.0);
  EXPECT_FALSE(c.time_curve.has_value());
  ASSERT_EQ(c.keys.size(), 2u);
  EXPECT_EQ(c.keys[1].frame, 48.0);
  EXPECT_EQ(c.keys[1].curve.values(), (std::vector<double>{0, 90}));
  EXPECT_EQ(c.keys[0].curve.degree(), 1);

  json d = base();
  d["frames"] = json::parse(R"j({"start": -5, "end": 10, "step": 3, "fps": 30})j");
  d["domain"] = json::parse(R"j({"min": [-1, -2, -3], "max": [1, 2, 3]})j");
  d["pivot"] = json::array({-1, 2, 0.25});
  d["angle_unit"] = "radians";
  d["channels"][0]["interpolation"] = "step";
  d["channels"][0]["amplitude"] = 2.5;
  d["channels"][0]["time_curve"] = json::parse(R"j({"degree": 1, "values": [0, 1]})j");
  d["$schema"] = "../schemas/animation.schema.json";
  const Animation b = parseAnimation(d.dump(), "a.json");
  EXPECT_EQ(b.frames, (FrameRange{-5, 10, 3}));
  EXPECT_EQ(b.fps, 30.0);
  ASSERT_TRUE(b.deformers[0].domain.has_value());
  EXPECT_EQ(b.deformers[0].domain->min, (Vec3{-1, -2, -3}));
  EXPECT_EQ(b.deformers[0].domain->max, (Vec3{1, 2, 3}));
  EXPECT_EQ(b.deformers[0].pivot, (Vec3{-1, 2, 0.25}));
  EXPECT_TRUE(b.deformers[0].radians);
  EXPECT_EQ(b.deformers[0].channels[0].interpolation, Interpolation::Step);
  EXPECT_EQ(b.deformers[0].channels[0].amplitude, 2.5);
  EXPECT_TRUE(b.deformers[0].channels[0].time_curve.has_value());
}

TEST(Animation, AllSixRotationOrders) {
  const std::pair<const char*, std::array<int, 3>> orders[] = {
      {"xyz", {0, 1, 2}}, {"xzy", {0, 2, 1}}, {"yxz", {1, 0, 2}},
      {"yzx", {1, 2, 0}}, {"zxy", {2, 0, 1}}, {"zyx", {2, 1, 0}}};
  for (const auto& [name, order] : orders) {
    json d = base();
    d["rotation_order"] = name;
    EXPECT_EQ(parseAnimation(d.dump(), "a.json").deformers[0].rotation_order, order) << name;
  }
  json d = base();
  d["rotation_order"] = "xxy";
  EXPECT_EQ(errorOf(d).where(), "a.json: /rotation_order");
}

TEST(Animation, AllTwentySevenTargetsParse) {
  json d = base();
  d["channels"] = json::array();
  for (const char* op : {"T", "S", "R"})
    for (const char* axis : {"x", "y", "z"})
      for (const char* coord : {"u", "v", "w"}) {
        json c = base()["channels"][0];
        c["target"] = std::string(op) + axis + "(" + coord + ")";
        d["channels"].push_back(c);
      }
  const Animation a = parseAnimation(d.dump(), "a.json");
  ASSERT_EQ(a.deformers[0].channels.size(), 27u);
  for (size_t i = 0; i < 27; ++i) {
    EXPECT_EQ(a.deformers[0].channels[i].target.index(), static_cast<int>(i));
    EXPECT_EQ(a.deformers[0].channels[i].target.name(), d["channels"][i]["target"].get<std::string>());
  }
}

TEST(Animation, EveryShippedExampleParses) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::testdata("anim"))) {
    if (e.path().extension() != ".json") continue;
    ++count;
    EXPECT_NO_THROW(loadAnimation(e.path().string())) << e.path();
  }
  EXPECT_GE(count, 6);
  const Animation tt = loadAnimation(test::testdata("anim/taper_twist.json"));
  ASSERT_EQ(tt.deformers[0].channels.size(), 3u);
  EXPECT_EQ(tt.deformers[0].channels[2].target.name(), "Rz(w)");
  const Animation spoon = loadAnimation(test::testdata("anim/hopping_spoon.json"));
  EXPECT_EQ(spoon.deformers[0].channels[0].amplitude, 30.0);
  EXPECT_TRUE(spoon.deformers[0].channels[0].time_curve->isPointsForm());
}

TEST(Animation, MissingFileIsInputMissing) {
  try {
    loadAnimation("/nonexistent/anim.json");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InputMissing);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/anim.json"), std::string::npos);
  }
}

TEST(Animation, BuiltInSchemaIsTheShippedFile) {
  const json built = json::parse(animationSchemaText());
  const json shipped =
      json::parse(test::readText(std::string(FCD_SOURCE_DIR) + "/schemas/animation.schema.json"));
  EXPECT_EQ(built, shipped);
  EXPECT_EQ(built["$schema"], "http://json-schema.org/draft-07/schema#");
}

}  // namespace
}  // namespace fcd
