// Running other programs for the audits (`audit solver`, `audit generator`): a shell
// command in a process group of its own, with a deadline, its output to files, stopped
// with hocbs (process/child_processes.hpp); and the small file helpers those audits share.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>

namespace hocbs::audit {

// A command template with its placeholders ({name}) replaced by `values` (given as
// they go into the command: quote paths first); "{{" and "}}" are literal braces, and
// "${NAME}" is left to the shell.
// Throws std::invalid_argument naming an unknown placeholder (and the known ones).
std::string expand_template(const std::string& command_template, const std::map<std::string, std::string>& values);

// `s` with every `from` replaced by `to` (left to right, not rescanning `to`).
std::string replace_all(std::string s, const std::string& from, const std::string& to);

// `s` quoted for /bin/sh (unchanged when it has no special characters).
std::string shell_quote(const std::string& s);

// At most `limit` bytes of a file ("" if it cannot be read).
std::string read_small_file(const std::filesystem::path& file, std::size_t limit = std::size_t{1} << 20);
// The last non-empty line of a file, at most 200 characters (for messages).
std::string last_line(const std::filesystem::path& file);
// The last `lines` non-empty lines of a file, joined by " | ", at most 600 characters.
std::string tail_lines(const std::filesystem::path& file, int lines);
// Writes a file; throws std::runtime_error when it cannot.
void write_text(const std::filesystem::path& file, const std::string& text);

struct ProcessOutcome {
    bool timed_out = false;
    bool signaled = false;
    int code = 0;  // exit code, or the signal
    double runtime_s = 0;
};

// Runs `command` under /bin/sh in a process group of its own, with stdin from
// /dev/null and stdout and stderr to the given files; kills the group at the deadline
// (and any leftovers at the end). The group is registered to be killed if hocbs is
// stopped.
ProcessOutcome run_shell(const std::string& command, const std::filesystem::path& out_file,
                         const std::filesystem::path& err_file, double deadline_s);

// "signal 11 (Segmentation fault)".
std::string signal_name(int sig);

}  // namespace hocbs::audit
