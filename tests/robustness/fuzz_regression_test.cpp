// Inputs the fuzzers found, kept in testdata/bad/ and replayed here through the library so
// that each stays fixed. One test per finding, named after what went wrong.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "anim/animation.h"
#include "core/diagnostics.h"
#include "core/error.h"
#include "io/format.h"
#include "support/golden.h"

namespace fcd {
namespace {

// fuzz_description, first run: nlohmann throws out_of_range (not parse_error) for a number
// beyond double, which escaped parseAnimation and ended as "internal" with exit 74.
TEST(FuzzRegression, NumberOverflowIsADataErrorWithItsPlace) {
  const std::string path = test::testdata("bad/anim/number_overflow.json");
  try {
    loadAnimation(path);
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
    EXPECT_EQ(e.where(), path + ":3:94");
    EXPECT_STREQ(e.what(), (path + ":3:94: invalid JSON: number overflow parsing '1e400'").c_str());
  }
}

// The error a registry reader gives for a file in testdata/bad/meshes/, read the way the
// fuzz targets read it (bytes in memory, no timeout: a hang or an abort fails the suite).
Error readError(const std::string& format, const std::string& name) {
  const std::string path = test::testdata("bad/meshes/" + name);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_FALSE(bytes.empty()) << path;
  const FormatRegistry registry = builtinFormats();
  Diagnostics diag;
  try {
    registry.byName(format)->read(bytes, name, diag);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << name << " was accepted";
  return Error(ErrorKind::DataInvalid, "", "");
}

// fuzz_off_reader, off-oom-8b5db34f and off-oom-fdc95f54: "OFF 0\v0-1 ..." on one line. The
// pre-check read counts 0 0 from the first line; OpenMesh 9.0 reads counts only after the
// first line, found the end of the stream, left them uninitialised and reserved ~8 GB.
TEST(FuzzRegression, OffCountsOnTheFirstLineAreRefused) {
  for (const char* name :
       {"off_counts_on_first_line_vtab.off", "off_counts_on_first_line_no_newline.off"}) {
    const Error e = readError("off", name);
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
    EXPECT_EQ(e.where(), std::string(name) + ":1");
  }
}

// fuzz_ply_reader, ply-timeout-077e9f8a: "format binary_little_endian com". OpenMesh 9.0's
// header loop never ends once reading the version as a float has failed.
TEST(FuzzRegression, PlyVersionThatIsNotANumberIsRefused) {
  const Error e = readError("ply", "ply_version_not_a_number.ply");
  EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
  EXPECT_STREQ(e.what(),
               "ply_version_not_a_number.ply:2: the PLY format version must be a "
               "number such as 1.0, not 'com'");
}

// fuzz_draco_reader, draco-oom-3fd36da7 and draco-oom-6715db1e: version 1.1 edgebreaker
// headers whose 32-bit face counts claim 117 and 387 million faces in 193 and 228 bytes;
// Draco 1.5.5 allocated 1.4 and 1.5 GB (CornerTable::Reset, vector::reserve) before failing.
TEST(FuzzRegression, DracoFaceCountsPastTheFileAreRefused) {
  for (const char* name : {"draco_faces_past_file_117M.drc", "draco_faces_past_file_387M.drc"}) {
    const Error e = readError("draco", name);
    EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
    EXPECT_EQ(e.where(), std::string(name) + ": byte 12");
  }
}

// fuzz_draco_reader, crash-19ef9656: a position attribute of type bool holding the byte 154.
// Draco's ConvertValue loads it as a bool (undefined behaviour, reported by UBSan).
TEST(FuzzRegression, DracoBoolAttributeIsRefused) {
  const Error e = readError("draco", "draco_bool_positions.drc");
  EXPECT_EQ(e.kind(), ErrorKind::DataInvalid);
  EXPECT_STREQ(e.what(),
               "draco_bool_positions.drc: the Draco POSITION attribute is of type "
               "bool, which fcdeform does not read");
}

}  // namespace
}  // namespace fcd
