// Small text files read and written whole: for messages (a file's last lines), for a
// program's output kept by an audit, for scratch files of tools.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace hocbs {

// At most `limit` bytes of a file ("" if it cannot be read).
std::string read_small_file(const std::filesystem::path& file,
                            std::size_t limit = std::size_t{1} << 20);
// The last non-empty line of a file, at most 200 characters (for messages).
std::string last_line(const std::filesystem::path& file);
// The last `lines` non-empty lines of a file, joined by " | ", at most 600 characters.
std::string tail_lines(const std::filesystem::path& file, int lines);
// Writes a file; throws std::runtime_error when it cannot.
void write_text(const std::filesystem::path& file, const std::string& text);

}  // namespace hocbs
