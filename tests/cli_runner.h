#pragma once
// Runs <build>/bin/aoctomap as a user would, capturing exit status, stdout and stderr.

#include "test_support.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace aoctomap::test
{
    struct ToolRun
    {
        int status = -1;
        std::string out, err;
    };

    /// `aoctomap <arguments>` (shell-quoted by the caller), stdin closed.
    inline ToolRun runTool(const std::string &arguments)
    {
        const std::string tag = std::to_string(::getpid());
        const std::string out = tmpPath("cli_out_" + tag), err = tmpPath("cli_err_" + tag);
        const std::string command =
            std::string(AOCTOMAP_BIN_DIR) + "/aoctomap " + arguments + " >" + out + " 2>" + err + " </dev/null";
        const int raw = std::system(command.c_str());
        ToolRun run;
        run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
        run.out = slurp(out);
        run.err = slurp(err);
        return run;
    }

    /// The last non-empty line (where the commands print their JSON summary).
    inline std::string lastLine(const std::string &text)
    {
        std::string line, last;
        std::istringstream in(text);
        while (std::getline(in, line))
            if (!line.empty())
                last = line;
        return last;
    }

    /// What follows "key": in a one-line JSON summary, or "" when the key is missing.
    inline std::string jsonValueText(const std::string &json, const std::string &key)
    {
        const std::string needle = "\"" + key + "\":";
        const std::size_t at = json.find(needle);
        return at == std::string::npos ? std::string() : json.substr(at + needle.size());
    }

    /// The integer value of `key` in a JSON summary, -1 when missing.
    inline long long jsonInteger(const std::string &json, const std::string &key)
    {
        const std::string text = jsonValueText(json, key);
        return text.empty() ? -1 : std::stoll(text);
    }

    /// The number value of `key` in a JSON summary, -1 when missing.
    inline double jsonNumber(const std::string &json, const std::string &key)
    {
        const std::string text = jsonValueText(json, key);
        return text.empty() ? -1 : std::stod(text);
    }
}  // namespace aoctomap::test
