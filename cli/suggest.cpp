#include "suggest.h"

#include "core/nearest.h"

namespace fcd::cli {

namespace {

bool isOption(const std::string& arg) {
  return arg.size() > 1 && arg[0] == '-';
}

// "--frames=3" names "--frames"; "-o" is "-o".
std::string optionName(const std::string& arg) {
  return arg.substr(0, arg.find('='));
}

std::vector<std::string> optionNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* option : app.get_options()) {
    for (const std::string& l : option->get_lnames()) names.push_back("--" + l);
    for (const std::string& s : option->get_snames()) names.push_back("-" + s);
  }
  return names;
}

bool knows(const CLI::App& app, const std::string& name) {
  const std::vector<std::string> names = optionNames(app);
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

CLI::App* chosenSubcommand(CLI::App& app, const std::vector<std::string>& args) {
  for (const std::string& arg : args) {
    if (isOption(arg)) continue;
    for (CLI::App* sub : app.get_subcommands({}))
      if (sub->get_name() == arg) return sub;
    return nullptr;
  }
  return nullptr;
}

std::optional<std::string> unknownCommandMessage(CLI::App& app,
                                                 const std::vector<std::string>& args) {
  for (const std::string& arg : args) {
    if (isOption(arg)) continue;
    std::vector<std::string> names;
    for (CLI::App* sub : app.get_subcommands({})) {
      if (sub->get_name() == arg) return std::nullopt;
      if (!sub->get_group().empty()) names.push_back(sub->get_name());  // hidden ones aside
    }
    std::string text = arg + ": no such command";
    if (const auto near = nearestName(arg, names)) text += "; did you mean '" + *near + "'?";
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    return text + (text.back() == '?' ? " " : "; ") + "the commands are " + list;
  }
  return std::nullopt;
}

std::optional<std::string> unknownOptionMessage(CLI::App& app, CLI::App& sub,
                                                const std::vector<std::string>& args) {
  bool after_sub = false;
  for (const std::string& arg : args) {
    if (arg == "--") break;
    if (!isOption(arg)) {
      after_sub = after_sub || arg == sub.get_name();
      continue;
    }
    const std::string name = optionName(arg);
    if (knows(app, name) || (after_sub && knows(sub, name))) continue;
    // "-qv": CLI11 splits short flags; leave those to its own message.
    if (name.size() > 2 && name[1] != '-') continue;
    std::vector<std::string> names = optionNames(sub);
    for (const std::string& n : optionNames(app)) names.push_back(n);
    std::string text = name + ": " + sub.get_name() + " has no such option";
    if (const auto near = nearestName(name, names)) text += "; did you mean '" + *near + "'?";
    return text + (text.back() == '?' ? " " : "; ") + "see 'fcdeform " + sub.get_name() +
           " --help'";
  }
  return std::nullopt;
}

}  // namespace fcd::cli
