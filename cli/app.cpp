#include "app.h"

#include <algorithm>

#include "commands.h"
#include "core/error.h"
#include "core/version.h"

namespace fcd::cli {

namespace {

const char* kExitCodes =
    "Exit codes:\n"
    "  0   success\n"
    "  2   bad command line\n"
    "  65  invalid description or mesh data\n"
    "  66  input missing or unreadable\n"
    "  73  output cannot be created (or exists; see --overwrite)\n"
    "  74  I/O error while writing\n";

// An error is one line on stderr, even when a library's message or a file name holds a
// line break.
std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

}  // namespace

void printWarning(const Context& ctx, const std::string& message) {
  if (!ctx.quiet) ctx.err << "fcdeform: warning: " << message << "\n";
}

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const FormatRegistry formats = builtinFormats();
  Context ctx{out, err, formats, false, {}};
  CLI::App app{"fcdeform: batch mesh deformation by keyframed factor curves", "fcdeform"};
  app.set_version_flag("--version", std::string("fcdeform ") + kVersion);
  app.require_subcommand(1);
  app.footer(kExitCodes);
  app.add_flag("-q,--quiet", ctx.quiet, "Print no warnings");
  setupDeform(app, ctx);
  setupValidate(app, ctx);
  setupInfo(app, ctx);
  setupSchema(app, ctx);
  setupFormats(app, ctx);

  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    // CLI11's own codes (100-127) never leave the program: help and version are 0, the rest 2.
    const int code = app.exit(e, out, err);
    return code == 0 ? 0 : 2;
  }
  try {
    return ctx.action ? ctx.action() : 2;
  } catch (const Error& e) {
    err << "fcdeform: error: " << oneLine(e.what()) << "\n";
    return exitCode(e.kind());
  } catch (const std::bad_alloc&) {
    err << "fcdeform: error: out of memory\n";
    return exitCode(ErrorKind::DataInvalid);
  } catch (const std::exception& e) {
    err << "fcdeform: error: internal: " << oneLine(e.what()) << "\n";
    return exitCode(ErrorKind::IoError);
  }
}

}  // namespace fcd::cli
