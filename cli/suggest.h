// Nearest-name hints for the command line: "did you mean 'deform'?" for a misspelt
// subcommand, "did you mean '--frames'?" for a misspelt option.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace fcd::cli {

// The subcommand |args| name (the first word that is no global flag), or nullptr.
CLI::App* chosenSubcommand(CLI::App& app, const std::vector<std::string>& args);

// "defrom: no such command; did you mean 'deform'? ..." when the first word of |args| that
// is no option names no subcommand; nullopt when it does (or there is none).
std::optional<std::string> unknownCommandMessage(CLI::App& app,
                                                 const std::vector<std::string>& args);

// "--frame: deform has no such option; did you mean '--frames'?" for the first option in
// |args| that neither |sub| nor the program knows; nullopt when all are known.
std::optional<std::string> unknownOptionMessage(CLI::App& app, CLI::App& sub,
                                                const std::vector<std::string>& args);

}  // namespace fcd::cli
