// `chainlab-cli completion bash`: a bash completion script made from the commands'
// declarations (command_table.cpp), the ones their parser and --help are made from.
#include <cstdio>
#include <map>
#include <set>
#include <string>

#include "chainlab/model/presets.hpp"
#include "cli_common.hpp"
#include "commands.hpp"

namespace chainlab::cli {

namespace {

struct CommandOptions {
    std::set<std::string> all;
    std::set<std::string> files;  // options whose value is a file or folder
};

CommandOptions declaredOptions(const CommandSpec& spec) {
    CommandOptions out;
    for (const OptionSpec& o : spec.options) {
        out.all.insert("--" + o.name);
        if (o.namesFile()) out.files.insert("--" + o.name);
    }
    out.all.insert("--help");
    return out;
}

std::string joined(const std::set<std::string>& words) {
    std::string text;
    for (const std::string& w : words) text += (text.empty() ? "" : " ") + w;
    return text;
}

void printBashScript() {
    std::set<std::string> names{"help"};
    std::set<std::string> fileOptions;
    std::map<std::string, CommandOptions> byCommand;
    for (const Command& c : commands()) {
        names.insert(c.spec.name);
        CommandOptions& options = byCommand[c.spec.name] = declaredOptions(c.spec);
        fileOptions.insert(options.files.begin(), options.files.end());
    }
    std::set<std::string> presets;
    for (const PresetInfo& p : listPresets()) presets.insert(p.name);
    std::printf(
        "# bash completion for chainlab-cli (made by `chainlab-cli completion bash`)\n"
        "_chainlab_cli() {\n"
        "    local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]}\n"
        "    if (( COMP_CWORD == 1 )); then\n"
        "        COMPREPLY=($(compgen -W \"%s --help --version\" -- \"$cur\"))\n"
        "        return\n"
        "    fi\n"
        "    case $prev in\n"
        "        --preset) COMPREPLY=($(compgen -W \"%s\" -- \"$cur\")); return ;;\n",
        joined(names).c_str(), joined(presets).c_str());
    std::string files;
    for (const std::string& o : fileOptions) files += (files.empty() ? "" : "|") + o;
    if (!files.empty()) {
        std::printf("        %s) COMPREPLY=($(compgen -f -- \"$cur\")); return ;;\n",
                    files.c_str());
    }
    std::printf("    esac\n    local options=\n    case ${COMP_WORDS[1]} in\n");
    for (const auto& [name, options] : byCommand) {
        std::printf("        %s) options=\"%s\" ;;\n", name.c_str(), joined(options.all).c_str());
    }
    std::printf(
        "        help) options=\"%s\" ;;\n"
        "    esac\n"
        "    COMPREPLY=($(compgen -W \"$options\" -- \"$cur\"))\n"
        "}\n"
        "complete -o default -F _chainlab_cli chainlab-cli\n",
        joined(names).c_str());
}

}  // namespace

int completionCommand(const Options& options) {
    const std::vector<std::string>& args = options.positionals();
    if (args.size() != 1 || args[0] != "bash") {
        std::fprintf(stderr, "chainlab-cli: completion needs the shell: bash (is \"%s\")\n",
                     args.empty() ? "" : args[0].c_str());
        return kExitBadInput;
    }
    printBashScript();
    return kExitOk;
}

}  // namespace chainlab::cli
