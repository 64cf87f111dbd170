// One setup function per subcommand: each binds its options into a struct and registers the
// action that runs it.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <istream>
#include <memory>
#include <ostream>

#include "io/format.h"
#include "log.h"

namespace fcd::cli {

struct Context {
  std::ostream& out;
  std::ostream& err;
  std::istream& in;
  const FormatRegistry& formats;
  bool quiet = false, verbose = false, log_json = false;
  std::unique_ptr<Log> log;     // made once the global flags are parsed
  std::function<int()> action;  // set by the subcommand that was chosen
};

void setupDeform(CLI::App& app, Context& ctx);
void setupCompare(CLI::App& app, Context& ctx);
void setupValidate(CLI::App& app, Context& ctx);
void setupInfo(CLI::App& app, Context& ctx);
void setupSchema(CLI::App& app, Context& ctx);
void setupFormats(CLI::App& app, Context& ctx);
void setupPlot(CLI::App& app, Context& ctx);
void setupPreview(CLI::App& app, Context& ctx);
void setupCompletions(CLI::App& app, Context& ctx);

// Prints a warning line (or JSON event) unless --quiet.
void printWarning(const Context& ctx, const std::string& message);

}  // namespace fcd::cli
