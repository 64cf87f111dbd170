// The hidden `completions bash|zsh` subcommand: prints a shell completion script made from the
// command line itself (its subcommands, their options, the choices a validator lists, and the
// registry's format names), so that the installed scripts cannot drift from the program. The
// build runs it to make the files `cmake --install` and the .deb put in place (packaging/).
#include <algorithm>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "commands.h"
#include "core/version.h"

namespace fcd::cli {

namespace {

// What an option's value completes to.
enum class ValueKind { None, Flag, Files, Choices };

struct OptionSpec {
  std::vector<std::string> names;  // "-o", "--output"
  std::string help;
  ValueKind kind = ValueKind::Flag;
  std::vector<std::string> choices;  // for Choices
  std::string value_name;            // "format", "normals", ...
};

struct PositionalSpec {
  std::string name, help;
};

struct CommandSpec {
  std::string name, help;
  std::vector<OptionSpec> options;
  std::vector<PositionalSpec> positionals;
};

// The names inside the "{a,b,c}" an IsMember validator adds to an option's type name.
std::vector<std::string> validatorChoices(const std::string& type_name) {
  std::vector<std::string> out;
  const auto open = type_name.find('{');
  const auto close = type_name.find('}', open == std::string::npos ? 0 : open);
  if (open == std::string::npos || close == std::string::npos) return out;
  std::string item;
  for (char c : type_name.substr(open + 1, close - open - 1)) {
    if (c == ',') {
      if (!item.empty()) out.push_back(item);
      item.clear();
    } else if (c != ' ') {
      item += c;
    }
  }
  if (!item.empty()) out.push_back(item);
  return out;
}

OptionSpec describeOption(const CLI::Option& opt, const FormatRegistry& formats) {
  OptionSpec spec;
  for (const std::string& s : opt.get_snames()) spec.names.push_back("-" + s);
  for (const std::string& l : opt.get_lnames()) spec.names.push_back("--" + l);
  spec.help = opt.get_description();
  if (opt.get_items_expected_max() == 0) return spec;  // a flag
  const auto& lnames = opt.get_lnames();
  const auto named = [&](const char* n) {
    return std::find(lnames.begin(), lnames.end(), n) != lnames.end();
  };
  spec.value_name = lnames.empty() ? "value" : lnames.front();
  if (named("format") || named("input-format")) {
    spec.kind = ValueKind::Choices;
    const bool reading = named("input-format");
    for (const FormatDescriptor& f : formats.all()) {
      const bool writes = f.canWrite();
      // --input-format names a mesh reader (point caches are told by their extension).
      if (reading ? f.canRead() : writes) spec.choices.push_back(f.name);
    }
  } else if (auto choices = validatorChoices(opt.get_type_name()); !choices.empty()) {
    spec.kind = ValueKind::Choices;
    spec.choices = std::move(choices);
  } else if (named("output")) {
    spec.kind = ValueKind::Files;
  } else {
    spec.kind = ValueKind::None;  // a number, a frame range, a pattern: nothing to offer
  }
  return spec;
}

CommandSpec describeCommand(const CLI::App& app, const FormatRegistry& formats) {
  CommandSpec spec;
  spec.name = app.get_name();
  spec.help = app.get_description();
  for (const CLI::Option* opt : app.get_options()) {
    if (opt->get_group().empty()) continue;  // hidden
    if (opt->get_positional() && !opt->nonpositional())
      spec.positionals.push_back({opt->get_name(true), opt->get_description()});
    else
      spec.options.push_back(describeOption(*opt, formats));
  }
  return spec;
}

std::string join(const std::vector<std::string>& words, const std::string& sep = " ") {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : sep) + w;
  return out;
}

std::vector<std::string> optionWords(const std::vector<OptionSpec>& options) {
  std::vector<std::string> words;
  for (const OptionSpec& o : options) words.insert(words.end(), o.names.begin(), o.names.end());
  return words;
}

// The cases of `case $prev in` for the options that take a value.
void printBashValueCases(std::ostream& out, const std::vector<OptionSpec>& options) {
  for (const OptionSpec& o : options) {
    if (o.kind == ValueKind::Flag) continue;
    out << "        " << join(o.names, "|") << ")\n          ";
    if (o.kind == ValueKind::Choices)
      out << "COMPREPLY=($(compgen -W \"" << join(o.choices) << "\" -- \"$cur\"))";
    else if (o.kind == ValueKind::Files)
      out << "_fcdeform_files";
    else
      out << "COMPREPLY=()";
    out << "\n          return 0 ;;\n";
  }
}

void printBash(std::ostream& out, const CommandSpec& top, const std::vector<CommandSpec>& subs) {
  std::vector<std::string> names;
  for (const CommandSpec& s : subs) names.push_back(s.name);
  std::vector<OptionSpec> global;  // the top level's options, which fall through to each one
  for (const OptionSpec& o : top.options)
    if (std::find(o.names.begin(), o.names.end(), "--version") == o.names.end() &&
        std::find(o.names.begin(), o.names.end(), "--help") == o.names.end())
      global.push_back(o);
  out << "# bash completion for fcdeform                             -*- shell-script -*-\n"
         "# Made by `fcdeform completions bash` (fcdeform "
      << kVersion
      << "); do not edit.\n"
         "\n"
         "_fcdeform_files() {\n"
         "  local IFS=$'\\n'\n"
         "  compopt -o filenames 2>/dev/null\n"
         "  COMPREPLY=($(compgen -f -- \"$cur\"))\n"
         "}\n"
         "\n"
         "_fcdeform() {\n"
         "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"\" sub=\"\" opts i\n"
         "  ((COMP_CWORD > 0)) && prev=\"${COMP_WORDS[COMP_CWORD - 1]}\"\n"
         "  COMPREPLY=()\n"
         "  # The first word that is not an option names the subcommand (no global option takes\n"
         "  # a value).\n"
         "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
         "    case \"${COMP_WORDS[i]}\" in\n"
         "      "
      << join(names, "|")
      << ")\n"
         "        sub=\"${COMP_WORDS[i]}\"\n"
         "        break ;;\n"
         "    esac\n"
         "  done\n"
         "  case \"$sub\" in\n"
         "    \"\")\n"
         "      if [[ \"$cur\" == -* ]]; then\n"
         "        COMPREPLY=($(compgen -W \""
      << join(optionWords(top.options))
      << "\" -- \"$cur\"))\n"
         "      else\n"
         "        COMPREPLY=($(compgen -W \""
      << join(names)
      << "\" -- \"$cur\"))\n"
         "      fi\n"
         "      return 0 ;;\n";
  for (const CommandSpec& s : subs) {
    out << "    " << s.name << ")\n      case \"$prev\" in\n";
    printBashValueCases(out, s.options);
    std::vector<std::string> words = optionWords(s.options);
    const std::vector<std::string> g = optionWords(global);
    words.insert(words.end(), g.begin(), g.end());
    out << "      esac\n      opts=\"" << join(words) << "\" ;;\n";
  }
  out << "  esac\n"
         "  if [[ \"$cur\" == -* ]]; then\n"
         "    COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n"
         "  else\n"
         "    _fcdeform_files\n"
         "  fi\n"
         "  return 0\n"
         "}\n"
         "complete -F _fcdeform fcdeform\n";
}

// Text inside a single-quoted zsh word and an _arguments description: no quotes, brackets or
// colons left unescaped; first line only.
std::string zshText(std::string text) {
  text = text.substr(0, text.find('\n'));
  std::string out;
  for (char c : text) {
    if (c == '\'')
      out += "'\\''";
    else if (c == '[' || c == ']' || c == ':' || c == '\\')
      out += std::string("\\") + c;
    else if (c == '`')
      continue;
    else
      out += c;
  }
  return out;
}

void printZshOption(std::ostream& out, const OptionSpec& o, const char* indent) {
  out << indent;
  if (o.names.size() > 1)
    out << "'(" << join(o.names) << ")'{" << join(o.names, ",") << "}'";
  else
    out << "'" << o.names.front();
  if (o.kind != ValueKind::Flag && o.names.size() == 1 && o.names.front().rfind("--", 0) == 0)
    out << "=";
  out << "[" << zshText(o.help) << "]";
  if (o.kind == ValueKind::Choices)
    out << ":" << o.value_name << ":(" << join(o.choices) << ")";
  else if (o.kind == ValueKind::Files)
    out << ":" << o.value_name << ":_files";
  else if (o.kind == ValueKind::None)
    out << ":" << o.value_name << ": ";
  out << "' \\\n";
}

void printZsh(std::ostream& out, const CommandSpec& top, const std::vector<CommandSpec>& subs) {
  out << "#compdef fcdeform\n"
         "# zsh completion for fcdeform. Made by `fcdeform completions zsh` (fcdeform "
      << kVersion
      << "); do not edit.\n"
         "\n"
         "_fcdeform() {\n"
         "  local curcontext=\"$curcontext\" state line ret=1\n"
         "  typeset -A opt_args\n"
         "  _arguments -C \\\n";
  for (const OptionSpec& o : top.options) printZshOption(out, o, "    ");
  out << "    '1: :->command' \\\n"
         "    '*:: :->arguments' && ret=0\n"
         "  case $state in\n"
         "    command)\n"
         "      local -a commands\n"
         "      commands=(\n";
  for (const CommandSpec& s : subs) out << "        '" << s.name << ":" << zshText(s.help) << "'\n";
  out << "      )\n"
         "      _describe -t commands 'fcdeform subcommand' commands && ret=0 ;;\n"
         "    arguments)\n"
         "      case $line[1] in\n";
  for (const CommandSpec& s : subs) {
    out << "        " << s.name << ")\n          _arguments \\\n";
    for (const OptionSpec& o : s.options) printZshOption(out, o, "            ");
    for (const OptionSpec& o : top.options)
      if (std::find(o.names.begin(), o.names.end(), "--version") == o.names.end() &&
          std::find(o.names.begin(), o.names.end(), "--help") == o.names.end())
        printZshOption(out, o, "            ");
    int index = 1;
    for (const PositionalSpec& p : s.positionals)
      out << "            '" << index++ << ":" << zshText(p.name) << ":_files' \\\n";
    out << "            && ret=0 ;;\n";
  }
  out << "      esac ;;\n"
         "  esac\n"
         "  return ret\n"
         "}\n"
         "\n"
         "_fcdeform \"$@\"\n";
}

}  // namespace

void setupCompletions(CLI::App& app, Context& ctx) {
  CLI::App* cmd = app.add_subcommand("completions", "Print a bash or zsh completion script");
  cmd->group("");  // hidden: the package installs its output
  auto shell = std::make_shared<std::string>();
  cmd->add_option("shell", *shell, "bash or zsh")
      ->required()
      ->check(CLI::IsMember({"bash", "zsh"}));
  cmd->callback([&app, &ctx, shell] {
    ctx.action = [&app, &ctx, shell] {
      const CommandSpec top = describeCommand(app, ctx.formats);
      std::vector<CommandSpec> subs;
      for (const CLI::App* sub : app.get_subcommands({}))
        if (!sub->get_group().empty()) subs.push_back(describeCommand(*sub, ctx.formats));
      if (*shell == "bash")
        printBash(ctx.out, top, subs);
      else
        printZsh(ctx.out, top, subs);
      return 0;
    };
  });
}

}  // namespace fcd::cli
