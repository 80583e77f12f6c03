// Command templates of the audits (`audit solver --cmd`, `audit generator --cmd`):
// placeholders such as {map} replaced by values the caller has quoted for the shell.
#pragma once

#include <map>
#include <string>

namespace hocbs::audit {

// A command template with its placeholders ({name}) replaced by `values` (given as
// they go into the command: quote paths first); "{{" and "}}" are literal braces, and
// "${NAME}" is left to the shell.
// Throws std::invalid_argument naming an unknown placeholder (and the known ones).
std::string expand_template(const std::string& command_template,
                            const std::map<std::string, std::string>& values);

// `s` with every `from` replaced by `to` (left to right, not rescanning `to`).
std::string replace_all(std::string s, const std::string& from, const std::string& to);

}  // namespace hocbs::audit
