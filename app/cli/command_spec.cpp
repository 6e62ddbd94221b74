#include "command_spec.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <memory>
#include <utility>

#include "chainlab/files/atomic_file.hpp"
#include "cli_common.hpp"

namespace chainlab::cli {

namespace {

constexpr std::size_t kHelpWidth = 96;
constexpr std::size_t kNameColumn = 25;

// Words of `text` in lines of at most `width` characters; hand breaks are kept.
std::string wrapped(const std::string& text, std::size_t width) {
    std::string out, line;
    auto flush = [&] {
        out += (out.empty() ? "" : "\n") + line;
        line.clear();
    };
    std::size_t at = 0;
    while (at < text.size()) {
        if (text[at] == '\n') {
            flush();
            ++at;
            continue;
        }
        if (text[at] == ' ') {
            ++at;
            continue;
        }
        const std::size_t end = std::min(text.find_first_of(" \n", at), text.size());
        const std::string word = text.substr(at, end - at);
        if (!line.empty() && line.size() + 1 + word.size() > width) flush();
        line += (line.empty() ? "" : " ") + word;
        at = end;
    }
    if (!line.empty()) flush();
    return out;
}

std::string optionUsage(const OptionSpec& o) {
    std::string text = "[--" + o.name + (o.isFlag() ? "" : " " + o.metavar) + "]";
    return o.repeatable ? text + "..." : text;
}

// CLI11's layout with the declaration's words: lower-case headings, the metavar alone after
// the option's name, descriptions wrapped and followed by the default.
class HelpFormatter : public CLI::Formatter {
  public:
    explicit HelpFormatter(const CommandSpec& spec) : spec_(spec) {
        column_width(kNameColumn);
        label("Positionals", "arguments");
    }
    std::string make_usage(const CLI::App*, std::string) const override {
        const std::string lead = "usage: chainlab-cli " + spec_.name;
        std::vector<std::string> words;
        for (const PositionalSpec& p : spec_.positionals) {
            words.push_back(p.many ? p.metavar + " [" + p.metavar + " ...]" : p.metavar);
        }
        for (const OptionSpec& o : spec_.options) words.push_back(optionUsage(o));
        std::string out = lead, line = lead;
        const std::string indent(std::min<std::size_t>(lead.size() + 1, 40), ' ');
        for (const std::string& w : words) {
            if (line.size() + 1 + w.size() > kHelpWidth) {
                out += "\n" + indent;
                line = indent;
            } else {
                out += " ";
                line += " ";
            }
            out += w;
            line += w;
        }
        return out + "\n";
    }
    std::string make_help(const CLI::App* app, std::string name,
                          CLI::AppFormatMode mode) const override {
        // CLI11 ends the options with a blank line and starts the footer with another.
        std::string text = CLI::Formatter::make_help(app, std::move(name), mode);
        for (std::size_t at = text.find("\n\n\n"); at != std::string::npos;
             at = text.find("\n\n\n", at)) {
            text.erase(at, 1);
        }
        return text;
    }
    std::string make_option_name(const CLI::Option* option, bool positional) const override {
        if (!positional) return CLI::Formatter::make_option_name(option, positional);
        return option->get_type_name() + (option->get_expected_max() > 1 ? " ..." : "");
    }
    std::string make_option_opts(const CLI::Option* option) const override {
        const OptionSpec* o = declared(option);
        return o != nullptr && !o->isFlag() ? " " + o->metavar : "";
    }
    std::string make_option_desc(const CLI::Option* option) const override {
        std::string text = option->get_description();
        if (!option->get_positional()) {
            const OptionSpec* o = declared(option);
            if (o != nullptr && !o->defaultValue.empty()) {
                text += " (default " + o->defaultValue + ")";
            }
            if (o != nullptr && o->repeatable) text += " (repeatable)";
        }
        return wrapped(text, kHelpWidth - kNameColumn);
    }

  private:
    const OptionSpec* declared(const CLI::Option* option) const {
        if (option->get_positional() || option->get_lnames().empty()) return nullptr;
        return spec_.find(option->get_lnames().front());
    }
    const CommandSpec& spec_;
};

struct BuiltApp {
    std::unique_ptr<CLI::App> app;
    std::vector<std::pair<const OptionSpec*, CLI::Option*>> options;
    std::vector<std::vector<std::string>> positionals;
};

BuiltApp buildApp(const CommandSpec& spec) {
    BuiltApp built;
    built.app = std::make_unique<CLI::App>(spec.summary, "chainlab-cli " + spec.name);
    CLI::App& app = *built.app;
    app.formatter(std::make_shared<HelpFormatter>(spec));
    app.option_defaults()->group("options");
    app.set_help_flag("-h,--help", "this help");
    app.allow_extras(true);  // worded by parseArguments, by the option's name
    if (!spec.notes.empty()) app.footer(spec.notes);
    built.positionals.resize(spec.positionals.size());
    for (std::size_t k = 0; k < spec.positionals.size(); ++k) {
        const PositionalSpec& p = spec.positionals[k];
        CLI::Option* option =
            app.add_option("argument" + std::to_string(k), built.positionals[k], p.description)
                ->type_name(p.metavar)
                ->group("arguments");
        if (!p.many) option->expected(1);
    }
    for (const OptionSpec& o : spec.options) {
        CLI::Option* option = nullptr;
        if (o.isFlag()) {
            option = app.add_flag("--" + o.name, o.description)->disable_flag_override();
        } else {
            option =
                app.add_option("--" + o.name, o.description)->type_name(o.metavar)->expected(1);
            if (o.repeatable) option->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
        }
        built.options.emplace_back(&o, option);
    }
    return built;
}

bool startsWith(const std::string& text, const std::string& prefix) {
    return text.compare(0, prefix.size(), prefix) == 0;
}

// CLI11's message, reworded as the other messages of chainlab-cli: the option first.
std::string worded(const CLI::ParseError& e, const CommandSpec& spec) {
    const std::string what = e.what();
    const std::size_t colon = what.find(": ");
    if (startsWith(what, "--") && colon != std::string::npos) {
        const std::string option = what.substr(0, colon), rest = what.substr(colon + 2);
        const OptionSpec* o = spec.find(option.substr(2));
        if (rest.find("missing") != std::string::npos && o != nullptr) {
            return option + " needs a value (" + o->metavar + ")";
        }
        if (startsWith(rest, "At Most")) return option + " is given more than once";
        return option + ": " + rest;
    }
    const std::string override = " was given a disallowed flag override";
    if (const std::size_t at = what.find(override); at != std::string::npos) {
        return "--" + what.substr(0, at) + " takes no value";
    }
    return what;
}

}  // namespace

bool OptionSpec::namesFile() const {
    return startsWith(metavar, "FILE") || metavar == "DIR" || startsWith(metavar, "PART");
}

const OptionSpec* CommandSpec::find(const std::string& optionName) const {
    for (const OptionSpec& o : options) {
        if (o.name == optionName) return &o;
    }
    return nullptr;
}

std::string helpText(const CommandSpec& spec) {
    return buildApp(spec).app->help();
}

ParseOutcome parseArguments(const CommandSpec& spec, const std::vector<std::string>& args,
                            Options& options, std::vector<std::string>& errors) {
    BuiltApp built = buildApp(spec);
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them so
    try {
        built.app->parse(reversed);
    } catch (const CLI::CallForHelp&) {
        return ParseOutcome::HelpAsked;
    } catch (const CLI::ParseError& e) {
        errors.push_back(worded(e, spec));
        return ParseOutcome::Refused;
    }
    for (const std::string& extra : built.app->remaining()) {
        errors.push_back(extra.size() > 1 && extra[0] == '-'
                             ? "unknown option " + extra.substr(0, extra.find('=')) +
                                   " (see chainlab-cli " + spec.name + " --help)"
                             : "unexpected argument \"" + extra + "\"");
    }
    if (!errors.empty()) return ParseOutcome::Refused;
    for (const std::vector<std::string>& values : built.positionals) {
        for (const std::string& v : values) options.addPositional(v);
    }
    for (const auto& [declared, option] : built.options) {
        if (declared->isFlag()) {
            if (option->count() > 0) options.add(declared->name, "");
        } else {
            for (const std::string& v : option->results()) options.add(declared->name, v);
        }
    }
    // Data on standard output must not be interleaved with the human-readable table.
    std::string toStdout;
    for (const OptionSpec& o : spec.options) {
        if (!isOutputOption(o.name) || !options.has(o.name) ||
            !isStandardStream(options.get(o.name))) {
            continue;
        }
        if (!toStdout.empty()) {
            errors.push_back("--" + toStdout + " and --" + o.name +
                             " both write to standard output (-): give one of them a file");
            return ParseOutcome::Refused;
        }
        toStdout = o.name;
    }
    if (!toStdout.empty() && spec.find("quiet") != nullptr && !options.has("quiet")) {
        options.add("quiet", "");
    }
    return ParseOutcome::Parsed;
}

}  // namespace chainlab::cli
