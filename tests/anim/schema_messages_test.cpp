// Schema violations in the description's words, read from the schema document itself.
#include "anim/schema_messages.h"

#include <gtest/gtest.h>

#include "anim/schema.h"

namespace fcd {
namespace {

using nlohmann::json;

std::string messageAt(const json& doc, const std::vector<std::string>& path) {
  return schemaMessage(json::parse(animationSchemaText()), doc, path, "FALLBACK");
}

TEST(SchemaMessages, ChoicesOfACartesianProductAreDescribedByPosition) {
  EXPECT_EQ(describeChoices({"Ax(1)", "Ax(2)", "Bx(1)", "Bx(2)", "Cx(1)", "Cx(2)", "Ay(1)", "Ay(2)",
                             "By(1)", "By(2)", "Cy(1)", "Cy(2)"}),
            "A, B or C, then x or y, then (1) or (2)");
  EXPECT_EQ(describeChoices({"linear", "step"}), "\"linear\" or \"step\"");
}

TEST(SchemaMessages, EnumNamesTheNearestAndTheChoices) {
  const json doc = {{"angle_unit", "Degree"}};
  EXPECT_EQ(messageAt(doc, {"angle_unit"}),
            "\"Degree\" is not an angle_unit; did you mean \"degrees\"? angle_unit is "
            "\"degrees\" or \"radians\"");
}

TEST(SchemaMessages, UnknownKeyListsTheKeysAllowedThere) {
  const json doc = {{"frames", {{"start", 1}, {"end", 2}, {"Step", 1}}}};
  EXPECT_EQ(messageAt(doc, {"frames"}),
            "unknown key \"Step\"; did you mean \"step\"? the keys here are \"end\", \"fps\", "
            "\"start\", \"step\"");
}

TEST(SchemaMessages, AProblemItCannotWordKeepsValijsonsText) {
  const json doc = {{"frames", {{"start", 1}, {"end", 2}, {"step", 0}}}};
  EXPECT_EQ(messageAt(doc, {"frames", "step"}), "FALLBACK");
  EXPECT_EQ(messageAt(doc, {"nowhere"}), "FALLBACK");
}

}  // namespace
}  // namespace fcd
