// `chainlab-cli completion bash`: a bash completion script made from the command table, so the
// options it offers are the ones each command's --help lists (a test checks that they are the
// ones the command takes).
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

bool isValueStart(char c) {
    return c >= 'A' && c <= 'Z';
}

// Every "--name" of a usage text, and whether the word after it (FILE, DIR, PART.json) names a
// file; option names are lower-case letters, digits and dashes.
CommandOptions optionsInUsage(const std::string& usage) {
    CommandOptions out;
    auto nameChar = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
    };
    for (std::size_t at = usage.find("--"); at != std::string::npos; at = usage.find("--", at)) {
        std::size_t end = at + 2;
        while (end < usage.size() && nameChar(usage[end])) ++end;
        if (end == at + 2 || usage[at + 2] == '-') {
            at = end;
            continue;
        }
        const std::string name = usage.substr(at, end - at);
        out.all.insert(name);
        if (end + 1 < usage.size() && usage[end] == ' ' && isValueStart(usage[end + 1])) {
            const std::string value =
                usage.substr(end + 1, usage.find_first_of(" ]\n", end + 1) - end - 1);
            if (value.rfind("FILE", 0) == 0 || value == "DIR" || value.rfind("PART", 0) == 0) {
                out.files.insert(name);
            }
        }
        at = end;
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
        names.insert(c.name);
        byCommand[c.name] = optionsInUsage(commandUsage(c));
        fileOptions.insert(byCommand[c.name].files.begin(), byCommand[c.name].files.end());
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

int completionCommand(const Arguments& args) {
    if (helpRequested("completion", args)) return kExitOk;
    if (args.size() != 1 || args[0] != "bash") {
        std::fprintf(stderr, "chainlab-cli: completion needs the shell: bash (is \"%s\")\n",
                     args.empty() ? "" : args[0].c_str());
        return kExitBadInput;
    }
    printBashScript();
    return kExitOk;
}

}  // namespace chainlab::cli
