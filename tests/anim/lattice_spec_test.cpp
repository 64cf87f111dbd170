// A deformer's "lattice" (issue 15): points, interpolation, keyed offsets and their blend,
// refused in version 1 with a message naming version 2, the size limits checked with messages
// that name them, and mistakes explained in the file's words.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "anim/animation.h"
#include "core/error.h"
#include "support/golden.h"

namespace fcd {
namespace {

using nlohmann::json;

json doc(int version) {
  return {
      {"version", version}, {"frames", {{"start", 1}, {"end", 4}}}, {"channels", json::array()}};
}

json offsets(std::size_t n, double dx) {
  json o = json::array();
  for (std::size_t i = 0; i < n; ++i) o.push_back({dx * static_cast<double>(i), 0, -1});
  return o;
}

std::string messageOf(const json& d) {
  try {
    parseAnimation(d.dump(), "a.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << d.dump();
  return "";
}

TEST(LatticeSpec, ParsesPointsInterpolationKeysAndBlend) {
  json d = doc(2);
  d["lattice"] = {{"points", {2, 3, 4}},
                  {"interpolation", "bspline"},
                  {"blend", "step"},
                  {"keys",
                   {{{"frame", 1}, {"offsets", offsets(24, 0.5)}},
                    {{"frame", 3.5}, {"offsets", offsets(24, 0)}}}}};
  const Animation a = parseAnimation(d.dump(), "a.json");
  ASSERT_TRUE(a.deformers[0].lattice.has_value());
  const LatticeSpec& s = *a.deformers[0].lattice;
  EXPECT_EQ(s.points, (std::array<int, 3>{2, 3, 4}));
  EXPECT_EQ(s.count(), 24u);
  EXPECT_EQ(s.interpolation, LatticeInterpolation::BSpline);
  EXPECT_EQ(s.blend, LatticeBlend::Step);
  ASSERT_EQ(s.keys.size(), 2u);
  EXPECT_EQ(s.keys[1].frame, 3.5);
  ASSERT_EQ(s.keys[0].offsets.size(), 24u);
  EXPECT_EQ(s.keys[0].offsets[5], (Vec3{2.5, 0, -1}));
}

TEST(LatticeSpec, DefaultsAreBernsteinLinearAndNoKeys) {
  json d = doc(2);
  d["lattice"] = {{"points", {3, 3, 7}}};
  const LatticeSpec s = *parseAnimation(d.dump(), "a.json").deformers[0].lattice;
  EXPECT_EQ(s.interpolation, LatticeInterpolation::Bernstein);
  EXPECT_EQ(s.blend, LatticeBlend::Linear);
  EXPECT_TRUE(s.keys.empty());
  json l = doc(2);
  l["lattice"] = {{"points", {2, 2, 2}}, {"interpolation", "linear"}};
  EXPECT_EQ(parseAnimation(l.dump(), "a.json").deformers[0].lattice->interpolation,
            LatticeInterpolation::Linear);
  // No lattice: none parsed.
  EXPECT_FALSE(parseAnimation(doc(2).dump(), "a.json").deformers[0].lattice.has_value());
}

TEST(LatticeSpec, InsideADeformerOfAStack) {
  json d = doc(2);
  d.erase("channels");
  d["deformers"] = {{{"channels", json::array()}},
                    {{"lattice", {{"points", {4, 2, 2}}}}, {"channels", json::array()}}};
  const Animation a = parseAnimation(d.dump(), "a.json");
  EXPECT_FALSE(a.deformers[0].lattice.has_value());
  ASSERT_TRUE(a.deformers[1].lattice.has_value());
  EXPECT_EQ(a.deformers[1].lattice->points[0], 4);
}

TEST(LatticeSpec, RefusedInVersion1NamingVersion2) {
  json d = doc(1);
  d["lattice"] = {{"points", {3, 3, 7}}};
  const std::string m = messageOf(d);
  EXPECT_NE(m.find("a.json: /lattice"), std::string::npos) << m;
  EXPECT_NE(m.find("\"version\": 2"), std::string::npos) << m;
}

TEST(LatticeSpec, AtTheTopLevelBesideDeformersIsMisplaced) {
  json d = doc(2);
  d.erase("channels");
  d["deformers"] = {{{"channels", json::array()}}};
  d["lattice"] = {{"points", {2, 2, 2}}};
  const std::string m = messageOf(d);
  EXPECT_NE(m.find("/lattice"), std::string::npos) << m;
  EXPECT_NE(m.find("inside a deformer"), std::string::npos) << m;
}

TEST(LatticeSpec, PointsPerDirectionLimitIsNamed) {
  json d = doc(2);
  d["lattice"] = {{"points", {3, 65, 7}}};
  const std::string m = messageOf(d);
  EXPECT_NE(m.find("/lattice/points/1"), std::string::npos) << m;
  EXPECT_NE(m.find("limit of 64 per direction"), std::string::npos) << m;
  // 64 is allowed: 64 × 64 × 64 is exactly the 2^18 control points allowed.
  json ok = doc(2);
  ok["lattice"] = {{"points", {64, 64, 64}}};
  EXPECT_EQ(parseAnimation(ok.dump(), "a.json").deformers[0].lattice->count(), kMaxLatticePoints);
  // A huge count is refused by its size, before anything is made of it.
  json huge = doc(2);
  huge["lattice"] = {{"points", {2, 2, 1000000000000LL}}};
  EXPECT_NE(messageOf(huge).find("limit of 64 per direction"), std::string::npos);
}

TEST(LatticeSpec, FewerThanTwoPointsOrNonIntegersAreRefused) {
  json d = doc(2);
  d["lattice"] = {{"points", {1, 3, 3}}};
  const std::string m = messageOf(d);
  EXPECT_NE(m.find("/lattice/points/0"), std::string::npos) << m;
  EXPECT_NE(m.find("at least 2 points"), std::string::npos) << m;
  json f = doc(2);
  f["lattice"] = {{"points", {2.5, 3, 3}}};
  EXPECT_NE(messageOf(f).find("/lattice/points/0"), std::string::npos);
  json two = doc(2);
  two["lattice"] = {{"points", {2, 3}}};
  EXPECT_NE(messageOf(two).find("/lattice/points"), std::string::npos);
}

TEST(LatticeSpec, OffsetCountMustMatchThePoints) {
  json d = doc(2);
  d["lattice"] = {{"points", {2, 2, 3}}, {"keys", {{{"frame", 1}, {"offsets", offsets(11, 1)}}}}};
  const std::string m = messageOf(d);
  EXPECT_NE(m.find("/lattice/keys/0/offsets"), std::string::npos) << m;
  EXPECT_NE(m.find("expected 12 offsets"), std::string::npos) << m;
  EXPECT_NE(m.find("not 11"), std::string::npos) << m;
}

TEST(LatticeSpec, KeyFramesIncreaseStrictly) {
  json d = doc(2);
  d["lattice"] = {
      {"points", {2, 2, 2}},
      {"keys",
       {{{"frame", 2}, {"offsets", offsets(8, 1)}}, {{"frame", 2}, {"offsets", offsets(8, 1)}}}}};
  const std::string m = messageOf(d);
  EXPECT_NE(m.find("/lattice/keys/1/frame"), std::string::npos) << m;
  EXPECT_NE(m.find("increase strictly"), std::string::npos) << m;
}

TEST(LatticeSpec, SchemaMistakesInTheFilesWords) {
  json d = doc(2);
  d["lattice"] = {{"points", {2, 2, 2}}, {"interpolation", "cubic"}};
  const std::string m = messageOf(d);
  EXPECT_NE(m.find("/lattice/interpolation"), std::string::npos) << m;
  EXPECT_NE(m.find("bspline"), std::string::npos) << m;
  json k = doc(2);
  k["lattice"] = {{"points", {2, 2, 2}}, {"blnd", "step"}};
  const std::string mk = messageOf(k);
  EXPECT_NE(mk.find("did you mean \"blend\""), std::string::npos) << mk;
  json missing = doc(2);
  missing["lattice"] = {{"interpolation", "linear"}};
  EXPECT_NE(messageOf(missing).find("points"), std::string::npos);
  json vec = doc(2);
  vec["lattice"] = {{"points", {2, 2, 2}}, {"keys", {{{"frame", 1}, {"offsets", {{1, 2}}}}}}};
  EXPECT_NE(messageOf(vec).find("/lattice/keys/0/offsets/0"), std::string::npos);
}

TEST(LatticeSpec, TheCommandLineExits65NamingTheLimit) {
  const test::ScratchDir dir("lattice_limit");
  json d = doc(2);
  d["lattice"] = {{"points", {3, 3, 65}}};
  std::ofstream(dir / "big.json") << d.dump();
  const test::CliResult r = test::runCli({"validate", dir / "big.json"});
  EXPECT_EQ(r.code, 65);
  EXPECT_NE(r.err.find("/lattice/points/2: 65 points exceed the limit of 64 per direction"),
            std::string::npos)
      << r.err;
  // The example in testdata is valid.
  EXPECT_EQ(test::runCli({"validate", test::testdata("anim/hopping_spoon_lattice.json")}).code, 0);
}

}  // namespace
}  // namespace fcd
