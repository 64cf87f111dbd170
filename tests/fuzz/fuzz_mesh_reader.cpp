// libFuzzer target for one mesh reader, chosen at compile time by its registry name
// (FCD_FUZZ_FORMAT). A reader may only return a mesh that checkMesh accepts or throw
// fcd::Error; anything else (another exception, a crash, a sanitizer report, a hang, a huge
// allocation, or a library printing to std::cerr, which would put a second line on
// fcdeform's stderr) is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "core/diagnostics.h"
#include "core/error.h"
#include "io/format.h"
#include "mesh/mesh.h"

#ifndef FCD_FUZZ_FORMAT
#error "compile with -DFCD_FUZZ_FORMAT=\"<format name>\""
#endif

namespace {

const fcd::FormatDescriptor& format() {
  static const fcd::FormatRegistry registry = fcd::builtinFormats();
  static const fcd::FormatDescriptor* f = registry.byName(FCD_FUZZ_FORMAT);
  if (!f || !f->canRead()) std::abort();  // a misconfigured target, not a finding
  return *f;
}

// What the libraries write to std::cerr (OpenMesh does, past its own omerr() streams).
std::ostringstream& cerrCapture() {
  static std::ostringstream captured;
  static std::streambuf* const original = std::cerr.rdbuf(captured.rdbuf());
  (void)original;
  return captured;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::ostringstream& printed = cerrCapture();
  printed.str("");
  fcd::Diagnostics diag;
  try {
    const fcd::Mesh mesh = format().read(bytes, "fuzz", diag);
    fcd::checkMesh(mesh, "fuzz");
  } catch (const fcd::Error&) {
    // Rejected cleanly.
  }
  if (!printed.str().empty()) {
    std::fprintf(stderr, "the reader printed to std::cerr: %s\n", printed.str().c_str());
    std::abort();
  }
  return 0;
}
