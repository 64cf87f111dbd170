// Description version 2: one deformer's fields at the top level or a list of deformers, spaces
// and their "up" shorthand, "domain": "input", bends and masks; every version-2 field refused in
// a version-1 file with a message that names version 2; mistakes explained in the file's words.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "anim/animation.h"
#include "core/error.h"

namespace fcd {
namespace {

using nlohmann::json;

json channel(const std::string& target) {
  return json::parse(R"j({"target": ")j" + target +
                     R"j(", "keys": [{"frame": 1, "curve": {"degree": 1, "values": [0, 1]}}]})j");
}

json doc(int version) {
  return {{"version", version}, {"frames", {{"start", 1}, {"end", 4}}}};
}

Error errorOf(const json& d) {
  try {
    parseAnimation(d.dump(), "a.json");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "accepted: " << d.dump();
  return Error(ErrorKind::Usage, "", "");
}

TEST(Version2, OneDeformersFieldsAtTheTopLevel) {
  json d = doc(2);
  d["up"] = "y";
  d["pivot"] = {0.5, 0.5, 0};
  d["channels"] = {channel("Bx(w)"), channel("M(w)"), channel("Rz(w)")};
  const Animation a = parseAnimation(d.dump(), "a.json");
  EXPECT_EQ(a.version, 2);
  ASSERT_EQ(a.deformers.size(), 1u);
  const DeformerSpec& s = a.deformers[0];
  EXPECT_FALSE(s.space.identity);
  // "up": "y": local w is world +y, local v world −z, exactly.
  EXPECT_EQ(s.space.toLocal({0, 1, 0}).z, 1.0);
  EXPECT_EQ(s.space.toLocal({0, 0, 1}).y, -1.0);
  EXPECT_EQ(s.space.toLocal({1, 0, 0}).x, 1.0);
  ASSERT_EQ(s.channels.size(), 3u);
  EXPECT_EQ(s.channels[0].target.op, Op::Bend);
  EXPECT_EQ(s.channels[0].target.name(), "Bx(w)");
  EXPECT_EQ(s.channels[1].target.op, Op::Mask);
  EXPECT_EQ(s.channels[1].target.name(), "M(w)");
}

TEST(Version2, AStackOfDeformersWithSpacesAndInputDomains) {
  json d = doc(2);
  d["deformers"] = json::array();
  d["deformers"].push_back({{"name", "bend the arm"},
                            {"space", {{"origin", {0.2, 0, 1.1}}, {"rotation", {0, -90, 0}}}},
                            {"channels", {channel("By(w)")}}});
  d["deformers"].push_back({{"domain", "input"},
                            {"angle_unit", "radians"},
                            {"space", {{"rotation", {0, 0, 0.5}}, {"rotation_order", "zyx"}}},
                            {"channels", {channel("Ry(v)")}}});
  const Animation a = parseAnimation(d.dump(), "a.json");
  ASSERT_EQ(a.deformers.size(), 2u);
  EXPECT_EQ(a.deformers[0].name, "bend the arm");
  // rotation [0, −90, 0] degrees: local w (third column) is world −x; the origin is kept.
  const Space& s = a.deformers[0].space;
  EXPECT_EQ(s.rotation.m[0][2], -1.0);
  EXPECT_EQ(s.rotation.m[1][2], 0.0);
  EXPECT_EQ(s.origin.z, 1.1);
  EXPECT_TRUE(a.deformers[1].domain_from_input);
  EXPECT_FALSE(a.deformers[1].domain.has_value());
  // Radians in the second deformer's space: cos 0.5 about z.
  EXPECT_NEAR(a.deformers[1].space.rotation.m[0][0], std::cos(0.5), 1e-16);
  EXPECT_EQ(a.allChannels().size(), 2u);
}

TEST(Version2, Version1FilesRefuseEveryVersion2FieldNamingVersion2) {
  for (const auto& [key, value] : std::vector<std::pair<std::string, json>>{
           {"space", {{"origin", {0, 0, 1}}}}, {"up", "y"}, {"deformers", {{{"channels", json::array()}}}}}) {
    json d = doc(1);
    d["channels"] = json::array();
    d[key] = value;
    const Error e = errorOf(d);
    EXPECT_EQ(e.where(), "a.json: /" + key);
    EXPECT_NE(std::string(e.what()).find("needs \"version\": 2"), std::string::npos) << e.what();
  }
  json d = doc(1);
  d["channels"] = {channel("Bz(u)")};
  EXPECT_NE(std::string(errorOf(d).what()).find("target Bz(u) needs \"version\": 2"),
            std::string::npos);
  d["channels"] = {channel("M(u)")};
  EXPECT_NE(std::string(errorOf(d).what()).find("masks are new in version 2"), std::string::npos);
  d["channels"] = json::array();
  d["domain"] = "input";
  EXPECT_EQ(std::string(errorOf(d).what()),
            "a.json: /domain: \"domain\": \"input\" needs \"version\": 2");
}

TEST(Version2, MistakesOfLayout) {
  json d = doc(2);
  d["channels"] = json::array();
  d["deformers"] = {{{"channels", json::array()}}};
  EXPECT_EQ(std::string(errorOf(d).what()),
            "a.json: /channels: \"channels\" belongs inside a deformer when the file has "
            "\"deformers\"; move it into one of them");
  d = doc(2);
  EXPECT_EQ(std::string(errorOf(d).what()),
            "a.json: /: missing \"channels\" (required here: \"version\", \"frames\", "
            "\"channels\", or \"deformers\" instead)");
  d["deformers"] = json::array();
  EXPECT_EQ(std::string(errorOf(d).what()),
            "a.json: /deformers: expected at least 1 entry, not an empty list");
  d["deformers"] = {{{"up", "y"}, {"space", json::object()}, {"channels", json::array()}}};
  EXPECT_EQ(std::string(errorOf(d).what()),
            "a.json: /deformers/0/up: a deformer has \"space\" or its shorthand \"up\", not both");
  d["deformers"] = {{{"channels", {channel("Bz(u)"), channel("By(w)")}}}};
  EXPECT_EQ(std::string(errorOf(d).what()),
            "a.json: /deformers/0/channels/1/target: a deformer has at most one bend (Bz(u) is "
            "already here); stack another deformer for a second");
}

TEST(Version2, SchemaMistakesInTheDescriptionsWords) {
  json d = doc(2);
  d["deformers"] = {{{"domain", "inpt"}, {"channels", json::array()}}};
  EXPECT_EQ(std::string(errorOf(d).what()),
            "a.json: /deformers/0/domain: \"inpt\" is not a domain; did you mean \"input\"? "
            "domain is \"input\"");
  d["deformers"] = {{{"Space", json::object()}, {"channels", json::array()}}};
  EXPECT_NE(std::string(errorOf(d).what())
                .find("/deformers/0: unknown key \"Space\"; did you mean \"space\"?"),
            std::string::npos)
      << errorOf(d).what();
  d["deformers"] = {{{"up", "Y"}, {"channels", json::array()}}};
  EXPECT_EQ(std::string(errorOf(d).what()),
            "a.json: /deformers/0/up: \"Y\" is not an up; did you mean \"y\"? up is \"x\", "
            "\"y\" or \"z\"");
  // A bend about its own spine, and the list of targets with the new families.
  d["deformers"] = {{{"channels", {channel("Bx(u)")}}}};
  EXPECT_EQ(std::string(errorOf(d).what()),
            "a.json: /deformers/0/channels/0/target: \"Bx(u)\" is not a target; did you mean "
            "\"Tx(u)\"? target is T, S or R, then x, y or z, then (u), (v) or (w); or \"Bx(v)\", "
            "\"Bx(w)\", \"By(u)\", \"By(w)\", \"Bz(u)\" or \"Bz(v)\"; or M(u), M(v) or M(w)");
}

}  // namespace
}  // namespace fcd
