// What a chainlab-cli command takes, declared once: its options (name, metavar, description,
// default, flag or valued, repeatable) and its positional arguments. The parser (CLI11), the
// --help text and the bash completion are all made from this declaration, so they cannot
// disagree with each other or with what the command reads (Options refuses undeclared names).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace chainlab::cli {

class Options;

struct OptionSpec {
    OptionSpec(std::string name_, std::string metavar_, std::string description_,
               std::string defaultValue_ = "", bool repeatable_ = false)
        : name(std::move(name_)),
          metavar(std::move(metavar_)),
          description(std::move(description_)),
          defaultValue(std::move(defaultValue_)),
          repeatable(repeatable_) {}

    std::string name;          // without the leading dashes
    std::string metavar;       // the value's placeholder (FILE, N, WxH); empty: a flag
    std::string description;   // one paragraph, wrapped to the help's width
    std::string defaultValue;  // shown as "(default ...)"; empty: none stated
    bool repeatable = false;   // every occurrence kept (--set); otherwise once at most

    bool isFlag() const { return metavar.empty(); }
    // The value names a file or folder (FILE, DIR, PART.json): the completion offers files.
    bool namesFile() const;
};

struct PositionalSpec {
    PositionalSpec(std::string metavar_, std::string description_, bool many_ = false)
        : metavar(std::move(metavar_)), description(std::move(description_)), many(many_) {}

    std::string metavar;  // FIG, PART.json, SHELL
    std::string description;
    bool many = false;  // any number of them
};

struct CommandSpec {
    std::string name;
    std::string summary;  // one line: the commands table and the first line of --help
    std::vector<PositionalSpec> positionals;
    std::vector<OptionSpec> options;
    std::string notes;  // printed after the options (hand-wrapped lines)

    const OptionSpec* find(const std::string& optionName) const;
};

// The help text of `chainlab-cli NAME --help`: summary, usage, arguments, options, notes.
std::string helpText(const CommandSpec& spec);

enum class ParseOutcome { Parsed, HelpAsked, Refused };

// Parses the arguments after the command's name into `options` by the command's declaration.
// Refused: `errors` holds a line per problem, each naming the offending option or argument
// (every unknown one, not only the first). Then the rules of "-": at most one output option on
// standard output; one there implies --quiet when the command takes it.
ParseOutcome parseArguments(const CommandSpec& spec, const std::vector<std::string>& args,
                            Options& options, std::vector<std::string>& errors);

}  // namespace chainlab::cli
