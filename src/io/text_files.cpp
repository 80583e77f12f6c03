// Small text files read and written whole (io/text_files.hpp).
#include "io/text_files.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace hocbs {

namespace fs = std::filesystem;

std::string read_small_file(const fs::path& file, std::size_t limit) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return "";
    std::string out(limit, '\0');
    in.read(out.data(), static_cast<std::streamsize>(limit));
    out.resize(static_cast<std::size_t>(in.gcount()));
    return out;
}

// The last non-empty line of a file (for messages), at most 200 characters.
std::string last_line(const fs::path& file) {
    std::istringstream in(read_small_file(file));
    std::string line, last;
    while (std::getline(in, line))
        if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
    if (!last.empty() && last.back() == '\r') last.pop_back();
    return last.size() > 200 ? last.substr(0, 200) + "..." : last;
}

void write_text(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error(file.string() + ": cannot write file");
}

std::string tail_lines(const fs::path& file, int lines) {
    std::istringstream in(read_small_file(file));
    std::vector<std::string> kept;
    for (std::string line; std::getline(in, line);) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        kept.push_back(line);
        if (static_cast<int>(kept.size()) > lines) kept.erase(kept.begin());
    }
    std::string out;
    for (const std::string& l : kept) out += (out.empty() ? "" : " | ") + l;
    return out.size() > 600 ? out.substr(out.size() - 600) : out;
}

}  // namespace hocbs
