// Every format option that changes a file's bytes is in the manifest identity, so --resume
// never keeps frames written with another value. The identity is taken from the descriptors;
// this checks the descriptors tell the truth, by writing each option's two values.
#include <gtest/gtest.h>

#include "core/error.h"
#include "io/format.h"
#include "io/format_test_util.h"

namespace fcd::test {
namespace {

// Another valid value of |o| than its default.
int otherValue(const FormatOption& o) {
  if (o.is_switch) return 1;
  return o.default_value < o.max ? o.default_value + 1 : o.default_value - 1;
}

std::vector<std::string> optionArgs(const FormatOption& o, int value) {
  if (o.is_switch)
    return value ? std::vector<std::string>{"--" + o.name} : std::vector<std::string>{};
  return {"--" + o.name, std::to_string(value)};
}

CliResult deform(const std::string& format, const std::string& dir,
                 const std::vector<std::string>& extra) {
  std::vector<std::string> args{"deform",
                                testdata("anim/taper_twist.json"),
                                testdata("meshes/test_sphere.obj"),
                                "-o",
                                dir,
                                "--format",
                                format,
                                "--frames",
                                "1-2",
                                "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  return runCli(args);
}

// The bytes of every file in |dir| but the manifest, in name order.
std::string outputBytes(const ScratchDir& dir) {
  std::string all;
  for (const std::string& name : listDir(dir.path()))
    if (name.find(".manifest.json") == std::string::npos) all += name + "\n" + readText(dir / name);
  return all;
}

TEST(FormatIdentity, AnOptionThatChangesTheBytesIsInTheIdentity) {
  int checked = 0;
  const FormatRegistry registry = builtinFormats();
  for (const FormatDescriptor& f : registry.all()) {
    for (const FormatOption& o : f.options) {
      SCOPED_TRACE(f.name + " --" + o.name);
      ScratchDir base("id_" + f.name), other("id_" + f.name + "_other");
      // PLY's precision shows only in its ASCII form.
      const std::vector<std::string> context = f.name == "ply" && o.name == "precision"
                                                   ? std::vector<std::string>{"--ascii"}
                                                   : std::vector<std::string>{};
      ASSERT_EQ(deform(f.name, base.str(), context).code, 0);
      std::vector<std::string> changed = optionArgs(o, otherValue(o));
      changed.insert(changed.end(), context.begin(), context.end());
      ASSERT_EQ(deform(f.name, other.str(), changed).code, 0);
      const bool differ = outputBytes(base) != outputBytes(other);
      if (differ) {
        EXPECT_TRUE(o.changes_bytes) << "declared as not changing the bytes";
      }
      if (!o.changes_bytes) continue;
      // The same folder with the other value is another job, also for --resume.
      for (const char* mode : {"", "--resume"}) {
        std::vector<std::string> args = changed;
        if (*mode) args.push_back(mode);
        const CliResult r = deform(f.name, base.str(), args);
        EXPECT_EQ(r.code, 73) << mode << ": " << r.err;
        EXPECT_NE(r.err.find(identityKey(o.name)), std::string::npos) << r.err;
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 5);  // obj, off, ply x2, draco x2 declare options today
}

TEST(FormatIdentity, AnOptionOfAnotherFormatIsAnErrorNamingItsFormats) {
  ScratchDir dir("id_warn");
  std::vector<std::string> args{"deform",
                                testdata("anim/taper.json"),
                                testdata("meshes/cube.obj"),
                                "-o",
                                dir.str(),
                                "--frames",
                                "1",
                                "--format",
                                "obj",
                                "--draco-bits",
                                "9"};
  const CliResult r = runCli(args);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--draco-bits: applies to draco, not obj"), std::string::npos) << r.err;
  EXPECT_TRUE(listDir(dir.path()).empty());
  args.resize(args.size() - 2);
  args.push_back("--ascii");
  const CliResult ascii = runCli(args);
  EXPECT_EQ(ascii.code, 2) << ascii.err;
  EXPECT_NE(ascii.err.find("--ascii: applies to ply, not obj"), std::string::npos) << ascii.err;
}

TEST(FormatIdentity, FormatMayBeNamedByItsExtensionInAnyCase) {
  ScratchDir dir("id_ext");
  const CliResult r = runCli({"deform", testdata("anim/taper.json"), testdata("meshes/cube.obj"),
                              "-o", dir.str(), "--frames", "1", "--format", "DRC", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(listDir(dir.path()),
            (std::vector<std::string>{"cube.0001.drc", "cube.draco.manifest.json"}));
}

}  // namespace
}  // namespace fcd::test
