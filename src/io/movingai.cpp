// MovingAI .map/.scen reading and writing. Every rejection names file and line.
#include "io/movingai.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <ostream>
#include <sstream>
#include <tuple>
#include <unordered_map>

#include "core/distance_table.hpp"
#include "io/input_error.hpp"

namespace hocbs {

namespace {

constexpr std::string_view kKnownMapChars = ".GS@OTW";

// Splits text into lines, dropping a trailing '\r' (CRLF files) from each.
std::vector<std::string_view> split_lines(std::string_view text) {
    std::vector<std::string_view> lines;
    std::size_t begin = 0;
    while (begin < text.size()) {
        std::size_t end = text.find('\n', begin);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(begin, end - begin);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        lines.push_back(line);
        begin = end + 1;
    }
    return lines;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

bool is_blank(std::string_view s) { return trim(s).empty(); }

// Spaces and tabs at the end of a line are not content (docs/input.md).
std::string_view trim_end(std::string_view s) {
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

// A UTF-8 byte-order mark at the start of a file is skipped (docs/input.md).
std::string_view skip_bom(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    return text;
}

// Header keywords are matched without regard to case ("Type", "MAP").
std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return out;
}

// A printable rendering of one character for error messages.
std::string show_char(char c) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) return std::string("'") + c + "'";
    char buf[16];
    std::snprintf(buf, sizeof buf, "byte 0x%02x", u);
    return buf;
}

// Shortens long user text quoted in an error message.
std::string quote(std::string_view s) {
    std::string out;
    for (char c : s.substr(0, 40)) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\t')
            out += "\\t";
        else
            out += (u >= 0x20 && u < 0x7f) ? c : '?';
    }
    if (s.size() > 40) out += "...";
    return "'" + out + "'";
}

bool parse_int(std::string_view s, long long& value) {
    s = trim(s);
    if (s.empty()) return false;
    const char* first = s.data();
    if (*first == '+') ++first;
    auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), value);
    return ec == std::errc() && ptr == s.data() + s.size();
}

bool parse_double(std::string_view s, double& value) {
    s = trim(s);
    if (s.empty()) return false;
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    return ec == std::errc() && ptr == s.data() + s.size();
}

std::vector<std::string_view> split_on(std::string_view line, char sep) {
    std::vector<std::string_view> fields;
    std::size_t begin = 0;
    while (true) {
        const std::size_t end = line.find(sep, begin);
        fields.push_back(line.substr(begin, end == std::string_view::npos ? end : end - begin));
        if (end == std::string_view::npos) break;
        begin = end + 1;
    }
    return fields;
}

std::vector<std::string_view> split_whitespace(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t begin = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > begin) fields.push_back(line.substr(begin, i - begin));
    }
    return fields;
}

std::string show_point(Point p) {
    return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
}

}  // namespace

std::string read_file(const std::string& path, std::size_t max_bytes) {
    // Streams are read as streams (pipes, FIFOs, /dev/stdin have no size to ask for), in
    // chunks, so that an endless or binary source is refused early instead of filling
    // memory: a text file never holds a NUL byte.
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
        throw InputError(path, 0, "is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, std::string("cannot open file: ") + std::strerror(errno));
    std::string text;
    char chunk[1 << 16];
    int line = 1;
    while (in) {
        in.read(chunk, sizeof chunk);
        const auto got = static_cast<std::size_t>(in.gcount());
        if (got == 0) break;
        const std::string_view part(chunk, got);
        if (const std::size_t nul = part.find('\0'); nul != std::string_view::npos) {
            line += static_cast<int>(
                std::count(text.begin(), text.end(), '\n') +
                std::count(part.begin(), part.begin() + static_cast<long>(nul), '\n'));
            throw InputError(path, line, "not a text file (a NUL byte)");
        }
        if (text.size() + got > max_bytes)
            throw InputError(path, 0,
                             "is larger than " + std::to_string(max_bytes >> 20) +
                                 " MiB, the limit for this kind of file");
        text.append(part);
    }
    if (in.bad())
        throw InputError(path, 0, std::string("cannot read file: ") + std::strerror(errno));
    return text;
}

Grid parse_map(std::string_view text, const std::string& file, const MapReadOptions& options) {
    for (char c : options.blocked) {
        if (kKnownMapChars.find(c) == std::string_view::npos)
            throw InputError(
                file, 0,
                "the blocked set may only contain map characters .GS@OTW, got " + show_char(c));
    }
    text = skip_bom(text);
    const std::vector<std::string_view> lines = split_lines(text);
    if (lines.empty() || std::all_of(lines.begin(), lines.end(), is_blank))
        throw InputError(file, 1, "empty file: expected a MovingAI map header ('type octile')");

    long long height = -1, width = -1;
    bool have_type = false;
    std::size_t i = 0;
    for (; i < lines.size(); ++i) {
        const int line_no = static_cast<int>(i) + 1;
        const std::string_view line = trim(lines[i]);
        if (line.empty()) continue;
        const std::vector<std::string_view> words = split_whitespace(line);
        const std::string key = lower(words[0]);
        if (key == "map" && words.size() == 1) break;
        if (key != "type" && key != "height" && key != "width")
            throw InputError(file, line_no,
                             "unknown header line " + quote(line) +
                                 " (expected 'type', 'height', 'width' or 'map')");
        if (words.size() != 2)
            throw InputError(
                file, line_no,
                "header line " + quote(line) + " should be '" + std::string(key) + " <value>'");
        if (key == "type") {
            if (have_type) throw InputError(file, line_no, "duplicate 'type' header line");
            have_type = true;
            continue;
        }
        long long& target = key == "height" ? height : width;
        if (target >= 0)
            throw InputError(file, line_no, "duplicate '" + std::string(key) + "' header line");
        long long value = 0;
        if (!parse_int(words[1], value) || value <= 0)
            throw InputError(
                file, line_no,
                std::string(key) + " must be a positive integer, got " + quote(words[1]));
        if (value > kMaxMapSide)
            throw InputError(file, line_no,
                             std::string(key) + " " + std::to_string(value) +
                                 " is larger than the limit " + std::to_string(kMaxMapSide));
        target = value;
    }
    if (i == lines.size())
        throw InputError(file, static_cast<int>(lines.size()),
                         "the file ends before the 'map' line that starts the grid");
    const int map_line = static_cast<int>(i) + 1;
    if (height < 0) throw InputError(file, map_line, "the header has no 'height' line");
    if (width < 0) throw InputError(file, map_line, "the header has no 'width' line");
    if (height * width > kMaxMapCells)
        throw InputError(file, map_line,
                         "a " + std::to_string(width) + "x" + std::to_string(height) +
                             " map is larger than the limit of " + std::to_string(kMaxMapCells) +
                             " cells");

    const int w = static_cast<int>(width);
    const int h = static_cast<int>(height);
    std::vector<bool> blocked(static_cast<std::size_t>(w) * h);
    std::size_t row_index = i + 1;
    for (int y = 0; y < h; ++y, ++row_index) {
        if (row_index >= lines.size())
            throw InputError(file, static_cast<int>(lines.size()),
                             "the grid has " + std::to_string(y) + " rows, expected " +
                                 std::to_string(h) + " (the height)");
        const int line_no = static_cast<int>(row_index) + 1;
        const std::string_view row = trim_end(lines[row_index]);
        if (static_cast<int>(row.size()) != w)
            throw InputError(file, line_no,
                             "grid row " + std::to_string(y) + " has " +
                                 std::to_string(row.size()) + " characters, expected " +
                                 std::to_string(w) + " (the width)");
        for (int x = 0; x < w; ++x) {
            const char c = row[x];
            if (kKnownMapChars.find(c) == std::string_view::npos)
                throw InputError(
                    file, line_no,
                    "unknown map character " + show_char(c) + " at x=" + std::to_string(x));
            blocked[static_cast<std::size_t>(y) * w + x] =
                options.blocked.find(c) != std::string::npos;
        }
    }
    for (; row_index < lines.size(); ++row_index) {
        if (!is_blank(lines[row_index]))
            throw InputError(file, static_cast<int>(row_index) + 1,
                             "unexpected content after the " + std::to_string(h) +
                                 " grid rows (is the height right?)");
    }
    return Grid(w, h, std::move(blocked));
}

Grid read_map(const std::string& path, const MapReadOptions& options) {
    return parse_map(read_file(path), path, options);
}

namespace {

// Checks the version header; returns the index of the first row line.
std::size_t check_scen_header(const std::vector<std::string_view>& lines, const std::string& file) {
    std::size_t i = 0;
    while (i < lines.size() && is_blank(lines[i])) ++i;
    if (i == lines.size()) throw InputError(file, 1, "empty file: expected 'version 1'");
    const std::vector<std::string_view> words = split_whitespace(lines[i]);
    const int line_no = static_cast<int>(i) + 1;
    if (words.empty() || lower(words[0]) != "version")
        throw InputError(file, line_no,
                         "expected 'version 1' as the first line, got " + quote(trim(lines[i])));
    if (words.size() != 2 || (words[1] != "1" && words[1] != "1.0"))
        throw InputError(
            file, line_no,
            "unsupported scenario version " + quote(trim(lines[i])) + " (expected 'version 1')");
    return i + 1;
}

}  // namespace

std::vector<ScenRow> parse_scen(std::string_view text, const std::string& file, const Grid& grid,
                                int k) {
    if (k < 1) throw InputError(file, 0, "the number of agents must be at least 1");
    const std::vector<std::string_view> lines = split_lines(skip_bom(text));
    std::size_t i = check_scen_header(lines, file);

    static constexpr const char* kFieldNames[9] = {"bucket",     "map",     "map width",
                                                   "map height", "start x", "start y",
                                                   "goal x",     "goal y",  "optimal length"};
    std::vector<ScenRow> rows;
    std::unordered_map<Cell, int> start_owner, goal_owner;
    for (; i < lines.size() && static_cast<int>(rows.size()) < k; ++i) {
        if (is_blank(lines[i])) continue;
        const int line_no = static_cast<int>(i) + 1;
        std::vector<std::string_view> f = split_on(lines[i], '\t');
        if (f.size() != 9) f = split_whitespace(lines[i]);
        if (f.size() != 9)
            throw InputError(file, line_no,
                             "expected 9 tab-separated fields, found " + std::to_string(f.size()));
        long long v[9] = {};
        for (int c : {0, 2, 3, 4, 5, 6, 7}) {
            if (!parse_int(f[c], v[c]) || v[c] < INT32_MIN || v[c] > INT32_MAX)
                throw InputError(file, line_no,
                                 "field " + std::to_string(c + 1) + " (" + kFieldNames[c] +
                                     ") is not an integer: " + quote(f[c]));
        }
        ScenRow row;
        row.line = line_no;
        row.bucket = static_cast<int>(v[0]);
        row.map_name = std::string(trim(f[1]));
        row.map_width = static_cast<int>(v[2]);
        row.map_height = static_cast<int>(v[3]);
        row.start = {static_cast<int>(v[4]), static_cast<int>(v[5])};
        row.goal = {static_cast<int>(v[6]), static_cast<int>(v[7])};
        if (!parse_double(f[8], row.optimal_length))
            throw InputError(
                file, line_no,
                std::string("field 9 (optimal length) is not a number: ") + quote(f[8]));
        if (row.map_width != grid.width() || row.map_height != grid.height())
            throw InputError(file, line_no,
                             "the scenario is for a " + std::to_string(row.map_width) + "x" +
                                 std::to_string(row.map_height) + " map but the map is " +
                                 std::to_string(grid.width()) + "x" +
                                 std::to_string(grid.height()));
        const int agent = static_cast<int>(rows.size());
        for (auto [what, p, owner] :
             {std::tuple{"start", row.start, &start_owner}, {"goal", row.goal, &goal_owner}}) {
            if (!grid.in_bounds(p))
                throw InputError(file, line_no,
                                 std::string(what) + " " + show_point(p) + " is outside the " +
                                     std::to_string(grid.width()) + "x" +
                                     std::to_string(grid.height()) + " map");
            if (!grid.is_free(p))
                throw InputError(file, line_no,
                                 std::string(what) + " " + show_point(p) + " is on an obstacle");
            auto [it, fresh] = owner->emplace(grid.cell(p), agent);
            if (!fresh)
                throw InputError(file, line_no,
                                 std::string(what) + " " + show_point(p) + " is also the " + what +
                                     " of agent " + std::to_string(it->second) + " (line " +
                                     std::to_string(rows[it->second].line) + ")");
        }
        rows.push_back(std::move(row));
    }
    if (static_cast<int>(rows.size()) < k)
        throw InputError(file, 0,
                         std::to_string(k) + " agents requested but the file has only " +
                             std::to_string(rows.size()));
    return rows;
}

std::vector<ScenRow> read_scen(const std::string& path, const Grid& grid, int k) {
    return parse_scen(read_file(path), path, grid, k);
}

int count_scen_rows(const std::string& path) {
    const std::string text = read_file(path);
    const std::vector<std::string_view> lines = split_lines(skip_bom(text));
    int count = 0;
    for (std::size_t i = check_scen_header(lines, path); i < lines.size(); ++i) {
        if (!is_blank(lines[i])) ++count;
    }
    return count;
}

Instance read_instance(const std::string& map_path, const std::string& scen_path, int k,
                       const MapReadOptions& options) {
    Instance instance;
    instance.grid = read_map(map_path, options);
    instance.map_file = map_path;
    instance.scen_file = scen_path;
    for (const ScenRow& row : read_scen(scen_path, instance.grid, k)) {
        instance.starts.push_back(instance.grid.cell(row.start));
        instance.goals.push_back(instance.grid.cell(row.goal));
    }
    return instance;
}

void write_map(std::ostream& out, const Grid& grid) {
    out << "type octile\nheight " << grid.height() << "\nwidth " << grid.width() << "\nmap\n";
    for (int y = 0; y < grid.height(); ++y) {
        for (int x = 0; x < grid.width(); ++x) out << (grid.is_free(Point{x, y}) ? '.' : '@');
        out << '\n';
    }
}

void write_scen(std::ostream& out, const Instance& instance, const std::string& map_name) {
    PointDistances distance(instance.grid);  // O(cells) memory for any number of agents
    out << "version 1\n";
    for (int a = 0; a < instance.num_agents(); ++a) {
        const Point s = instance.grid.point(instance.starts[a]);
        const Point g = instance.grid.point(instance.goals[a]);
        const int d = distance(instance.starts[a], instance.goals[a]);
        out << 0 << '\t' << map_name << '\t' << instance.grid.width() << '\t'
            << instance.grid.height() << '\t' << s.x << '\t' << s.y << '\t' << g.x << '\t' << g.y
            << '\t' << (d >= DistanceTable::kUnreachable ? 0 : d) << '\n';
    }
}

void write_instance(const Instance& instance, const std::string& map_path,
                    const std::string& scen_path) {
    // Each file is written under a temporary name and renamed into place, the scenario
    // last: a run killed midway (or out of memory) leaves no truncated file behind.
    std::string map_name = map_path;
    if (const auto slash = map_name.find_last_of('/'); slash != std::string::npos)
        map_name = map_name.substr(slash + 1);
    std::ostringstream map_text, scen_text;
    write_map(map_text, instance.grid);
    write_scen(scen_text, instance, map_name);
    for (const auto& [path, text] :
         {std::pair{map_path, map_text.str()}, std::pair{scen_path, scen_text.str()}}) {
        const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
        {
            std::ofstream file(tmp, std::ios::binary);
            if (!file)
                throw InputError(path, 0,
                                 std::string("cannot write file: ") + std::strerror(errno));
            file.write(text.data(), static_cast<std::streamsize>(text.size()));
            if (!file.flush()) {
                std::remove(tmp.c_str());
                throw InputError(path, 0,
                                 std::string("cannot write file: ") + std::strerror(errno));
            }
        }
        if (std::rename(tmp.c_str(), path.c_str()) != 0) {
            const std::string why = std::strerror(errno);
            std::remove(tmp.c_str());
            throw InputError(path, 0, "cannot write file: " + why);
        }
    }
}

}  // namespace hocbs
