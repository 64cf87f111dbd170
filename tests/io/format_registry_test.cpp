// The registry as the one declaration of formats and their options: shared options agree, the
// CLI finds a format by name or extension in any case, and docs/formats.md's table is the
// registry's.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/error.h"
#include "io/format.h"
#include "io/format_test_util.h"

namespace fcd::test {
namespace {

TEST(FormatRegistry, FormatsThatShareAnOptionDeclareItAlike) {
  const FormatRegistry registry = builtinFormats();
  for (const FormatOption& first : registry.allOptions())
    for (const FormatDescriptor& f : registry.all())
      for (const FormatOption& o : f.options) {
        if (o.name != first.name) continue;
        SCOPED_TRACE(f.name + " --" + o.name);
        EXPECT_EQ(o.is_switch, first.is_switch);
        EXPECT_EQ(o.default_value, first.default_value);
        EXPECT_EQ(o.min, first.min);
        EXPECT_EQ(o.max, first.max);
        EXPECT_EQ(o.changes_bytes, first.changes_bytes);
        EXPECT_LE(o.min, o.default_value);
        EXPECT_LE(o.default_value, o.max);
      }
}

TEST(FormatRegistry, FindsAFormatByItsNameOrExtensionInAnyCase) {
  const FormatRegistry registry = builtinFormats();
  EXPECT_EQ(registry.find("drc"), registry.byName("draco"));
  EXPECT_EQ(registry.find("DRACO"), registry.byName("draco"));
  EXPECT_EQ(registry.find("Obj"), registry.byName("obj"));
  EXPECT_EQ(registry.find("GLB"), registry.byName("glb"));
  EXPECT_EQ(registry.find("tiff"), nullptr);
  EXPECT_EQ(registry.find(""), nullptr);
}

TEST(FormatRegistry, ResolvingGivesEveryOptionAndChecksItsRange) {
  const FormatRegistry registry = builtinFormats();
  const FormatDescriptor& draco = *registry.byName("draco");
  const FormatOptions all = draco.resolve({{"draco-bits", 9}});
  EXPECT_EQ(all.get("draco-bits"), 9);
  EXPECT_EQ(all.get("draco-speed"), 5);
  EXPECT_THROW(all.get("precision"), Error);  // draco does not declare it
  try {
    draco.resolve({{"draco-bits", 31}});
    FAIL() << "31 bits accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
    EXPECT_NE(std::string(e.what()).find("--draco-bits 31"), std::string::npos) << e.what();
  }
}

TEST(FormatRegistry, DocsTableIsTheRegistrys) {
  const CliResult r = runCli({"formats", "--markdown"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(std::string(FCD_SOURCE_DIR) + "/docs/formats.md");
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  const std::string begin = "<!-- formats-table: `fcdeform formats --markdown` -->\n",
                    end = "<!-- end of formats-table -->";
  const size_t a = text.find(begin), b = text.find(end);
  ASSERT_NE(a, std::string::npos) << "docs/formats.md has no formats-table marker";
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(text.substr(a + begin.size(), b - a - begin.size()), r.out)
      << "docs/formats.md's table differs from the registry; paste `fcdeform formats "
         "--markdown` between its markers";
}

TEST(FormatRegistry, CommandLineTakesEveryDeclaredOptionAndNamesItsFormats) {
  const CliResult r = runCli({"deform", "--help"});
  ASSERT_EQ(r.code, 0);
  const FormatRegistry registry = builtinFormats();
  for (const FormatOption& o : registry.allOptions()) {
    const size_t at = r.out.find("--" + o.name);
    ASSERT_NE(at, std::string::npos) << o.name;
    for (const std::string& f : registry.formatsWithOption(o.name))
      EXPECT_NE(r.out.find(f, at), std::string::npos) << o.name << " " << f;
  }
}

}  // namespace
}  // namespace fcd::test
