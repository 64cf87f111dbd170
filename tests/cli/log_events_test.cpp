// Every event --log-json prints validates against schemas/log-events.schema.json (the schema
// docs/log-events.md documents), and each event type there is one the program emits.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "support/golden.h"

namespace fcd {
namespace {

using test::runCli;
using test::testdata;

class LogEvents : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ifstream in(std::string(FCD_SOURCE_DIR) + "/schemas/log-events.schema.json");
    ASSERT_TRUE(in) << "schemas/log-events.schema.json is missing";
    doc_ = nlohmann::json::parse(in);
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(doc_);
    parser.populateSchema(adapter, schema_);
  }

  // Validates every stderr line of |err| and records its event type.
  void check(const std::string& err, const std::string& what) {
    std::istringstream lines(err);
    for (std::string line; std::getline(lines, line);) {
      nlohmann::json event;
      ASSERT_NO_THROW(event = nlohmann::json::parse(line)) << what << ": " << line;
      valijson::Validator validator;
      valijson::ValidationResults results;
      valijson::adapters::NlohmannJsonAdapter adapter(event);
      EXPECT_TRUE(validator.validate(schema_, adapter, &results)) << what << ": " << line;
      seen_.insert(event.value("event", std::string("?")));
    }
  }

  nlohmann::json doc_;
  valijson::Schema schema_;
  std::set<std::string> seen_;
};

TEST_F(LogEvents, EveryEmittedEventValidates) {
  const std::string anim = testdata("anim/taper_twist.json");
  test::ScratchDir out("log-events");
  auto r = runCli({"--log-json", "deform", anim, testdata("meshes/cube.obj"), "-o", out.str(),
                   "--frames", "1-3"});
  ASSERT_EQ(r.code, 0) << r.err;
  check(r.err, "deform");
  r = runCli({"--log-json", "deform", anim, testdata("meshes/cube.obj"), "-o", out.str(),
              "--frames", "1-4", "--resume"});
  ASSERT_EQ(r.code, 0) << r.err;
  check(r.err, "deform --resume");
  // A flat mesh warns (zero extent along z).
  const std::string quad = out / "quad.obj";
  std::ofstream(quad) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  test::ScratchDir flat("log-events-flat");
  r = runCli({"--log-json", "deform", anim, quad, "-o", flat.str(), "--frames", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  check(r.err, "deform flat");
  r = runCli({"--log-json", "deform", testdata("bad/syntax.json"), testdata("meshes/cube.obj"),
              "-o", flat.str()});
  EXPECT_EQ(r.code, 65) << r.err;
  check(r.err, "deform bad");
  r = runCli({"--log-json", "compare", testdata("meshes/cube.obj"), testdata("meshes/nope.obj")});
  EXPECT_EQ(r.code, 66) << r.err;
  check(r.err, "compare missing");

  // Every event type the schema defines was seen, and nothing else.
  std::set<std::string> defined;
  for (const auto& [name, def] : doc_["definitions"].items())
    for (const auto& e : def["properties"]["event"]["enum"]) defined.insert(e.get<std::string>());
  EXPECT_EQ(seen_, defined);
}

TEST_F(LogEvents, SchemaRejectsAnUnknownEvent) {
  // The check above can fail: an event of no documented shape does not validate.
  valijson::Validator validator;
  const nlohmann::json bogus = {{"event", "frame_written"}, {"frame", 1}};
  valijson::adapters::NlohmannJsonAdapter adapter(bogus);
  EXPECT_FALSE(validator.validate(schema_, adapter, nullptr));
}

}  // namespace
}  // namespace fcd
