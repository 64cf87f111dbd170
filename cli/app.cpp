#include "app.h"

#include <unistd.h>

#include <algorithm>

#include "commands.h"
#include "core/error.h"
#include "core/exit_codes.h"
#include "core/version.h"
#include "suggest.h"

namespace fcd::cli {

namespace {

// The exit-code table for --help's footer, from the one table: the rows that apply to
// |command| ("" for the program's own --help, which lists them all).
std::string exitCodesFooter(std::string_view command) {
  std::string text = "Exit codes:\n";
  for (const ExitCodeRow& row : kExitCodes) {
    if (!command.empty() && !row.appliesTo(command)) continue;
    std::string meaning(row.meaning);
    meaning.erase(std::remove(meaning.begin(), meaning.end(), '`'), meaning.end());
    std::string codes(row.codes);
    codes.resize(std::max<std::size_t>(codes.size() + 2, 10),
                 ' ');  // two blanks at least, for help2man
    text += "  " + codes + meaning + "\n";
  }
  return text;
}

// An error is one line on stderr, even when a library's message or a file name holds a
// line break.
std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

// CLI11's message ("--output is required", then "Run with --help for more information.") as
// one line that names the subcommand and where its options are listed.
std::string parseErrorLine(CLI::App& app, const CLI::ParseError& e,
                           const std::vector<std::string>& args) {
  CLI::App* sub = chosenSubcommand(app, args);
  if (sub && dynamic_cast<const CLI::ExtrasError*>(&e))
    if (const auto message = unknownOptionMessage(app, *sub, args)) return *message;
  std::string what = e.what();
  what = what.substr(0, what.find('\n'));
  const std::string command = sub ? "fcdeform " + sub->get_name() : std::string("fcdeform");
  return (sub ? sub->get_name() : std::string("fcdeform")) + ": " + what + "; see '" + command +
         " --help'";
}

}  // namespace

void printWarning(const Context& ctx, const std::string& message) {
  if (ctx.log) ctx.log->warning(message);
}

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
        std::istream& in) {
  const FormatRegistry formats = builtinFormats();
  Context ctx{out, err, in, formats, false, false, false, nullptr, {}};
  CLI::App app{"fcdeform: batch mesh deformation by keyframed factor curves", "fcdeform"};
  app.set_version_flag("--version", std::string("fcdeform ") + kVersion);
  app.require_subcommand(1);
  app.footer(exitCodesFooter(""));
  app.add_flag("-q,--quiet", ctx.quiet, "Print no warnings or progress");
  app.add_flag("-v,--verbose", ctx.verbose, "Print a line per frame");
  app.add_flag("--log-json", ctx.log_json,
               "Print one JSON object per event on stderr (frames, warnings, errors)");
  setupDeform(app, ctx);
  setupCompare(app, ctx);
  setupValidate(app, ctx);
  setupInfo(app, ctx);
  setupSchema(app, ctx);
  setupFormats(app, ctx);
  setupPlot(app, ctx);
  setupPreview(app, ctx);
  setupCompletions(app, ctx);  // hidden; cmd_completions.cpp
  // -q, -v and --log-json may also follow the subcommand, where scripts tend to put them.
  for (CLI::App* sub : app.get_subcommands({}))
    sub->footer(exitCodesFooter(sub->get_name()))->fallthrough();

  // A misspelt subcommand is named before CLI11 reads the rest as stray arguments.
  if (const auto message = unknownCommandMessage(app, args)) {
    err << "fcdeform: error: " << oneLine(*message) << "\n";
    return 2;
  }
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    // CLI11's own codes (100-127) never leave the program: help and version are 0, the rest 2
    // with one line in fcdeform's own form.
    if (e.get_exit_code() == 0) {
      app.exit(e, out, err);
      return 0;
    }
    err << "fcdeform: error: " << oneLine(parseErrorLine(app, e, args)) << "\n";
    return 2;
  }
  const LogMode mode = ctx.log_json  ? LogMode::Json
                       : ctx.quiet   ? LogMode::Quiet
                       : ctx.verbose ? LogMode::Verbose
                                     : LogMode::Normal;
  const bool tty = &err == &std::cerr && ::isatty(STDERR_FILENO);
  ctx.log = std::make_unique<Log>(err, mode, tty);
  try {
    return ctx.action ? ctx.action() : 2;
  } catch (const Error& e) {
    int code = exitCode(e.kind());
    ctx.log->error(oneLine(e.what()), code);
    return code;
  } catch (const std::bad_alloc&) {
    const int code = exitCode(ErrorKind::OutOfMemory);
    ctx.log->error("out of memory: the mesh or the frames do not fit in this machine's memory",
                   code);
    return code;
  } catch (const std::exception& e) {
    const int code = exitCode(ErrorKind::Internal);
    ctx.log->error(oneLine(std::string("internal error (please report it): ") + e.what()), code);
    return code;
  }
}

}  // namespace fcd::cli
