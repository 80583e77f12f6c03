// The MovingAI .map reader and writer and the Grid type.
#include "mapfv/grid.hpp"

#include <algorithm>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "mapfv/input_error.hpp"
#include "text.hpp"

namespace mapfv {

using detail::Line;

Grid::Grid(int width, int height) : width_(width), height_(height) {
    if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide ||
        static_cast<std::size_t>(width) * static_cast<std::size_t>(height) > kMaxCells)
        throw std::invalid_argument("mapfv::Grid: bad size " + std::to_string(width) + "x" +
                                    std::to_string(height));
    symbols_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), '.');
    blocked_.assign(symbols_.size(), 0);
    set_blocked_set(blocked_set_);
}

void Grid::set_blocked_set(const std::string& blocked) {
    for (char c : blocked)
        if (std::string_view("@OTWGS").find(c) == std::string_view::npos)
            throw std::invalid_argument("blocked map characters must be among \"@OTWGS\", not " +
                                        detail::quote_char(c));
    blocked_set_ = blocked;
    is_blocked_symbol_.fill(false);
    for (char c : blocked) is_blocked_symbol_[static_cast<unsigned char>(c)] = true;
    for (std::size_t i = 0; i < symbols_.size(); ++i)
        blocked_[i] = is_blocked_symbol_[static_cast<unsigned char>(symbols_[i])] ? 1 : 0;
}

void Grid::set_symbol(Cell c, char symbol) {
    if (kMapSymbols.find(symbol) == std::string_view::npos)
        throw std::invalid_argument("not a map character: " + detail::quote_char(symbol));
    symbols_[index(c)] = symbol;
    blocked_[index(c)] = is_blocked_symbol_[static_cast<unsigned char>(symbol)] ? 1 : 0;
}

std::size_t Grid::num_passable() const noexcept {
    std::size_t n = 0;
    for (auto b : blocked_) n += b == 0;
    return n;
}

std::size_t total_cells(const std::vector<SymbolCount>& counts) {
    std::size_t total = 0;
    for (const SymbolCount& c : counts) total += c.cells;
    return total;
}

std::string describe(const std::vector<SymbolCount>& counts) {
    std::string out;
    for (const SymbolCount& c : counts)
        out += (out.empty() ? "" : ", ") + std::to_string(c.cells) + " '" +
               std::string(1, c.symbol) + "'";
    return out;
}

std::vector<SymbolCount> cells_blocked_differently(const Grid& grid, std::string_view other) {
    for (char c : other)
        if (std::string_view("@OTWGS").find(c) == std::string_view::npos)
            throw std::invalid_argument("blocked map characters must be among \"@OTWGS\", not " +
                                        detail::quote_char(c));
    std::array<std::size_t, 256> count{};
    for (std::size_t i = 0; i < grid.size(); ++i)
        ++count[static_cast<unsigned char>(grid.symbol(grid.cell(i)))];
    const std::string& here = grid.blocked_set();
    std::vector<SymbolCount> out;
    for (char c : kMapSymbols) {
        const bool blocked_here = here.find(c) != std::string::npos;
        const bool blocked_there = other.find(c) != std::string_view::npos;
        const std::size_t n = count[static_cast<unsigned char>(c)];
        if (blocked_here != blocked_there && n > 0) out.push_back({c, n});
    }
    return out;
}

Grid Grid::from_rows(const std::vector<std::string>& rows, const MapOptions& options) {
    std::string text = "type octile\nheight " + std::to_string(rows.size()) + "\nwidth " +
                       std::to_string(rows.empty() ? 0 : rows.front().size()) + "\nmap\n";
    for (const auto& r : rows) text += r + "\n";
    return parse_map(text, "<rows>", options);
}

namespace {

// One header value: "height 32" -> 32, with the checks of docs/formats.md.
int header_size(const Line& line, std::string_view key, std::string_view value,
                const std::string& file) {
    auto v = detail::parse_int64(value);
    if (!v)
        throw InputError(file, line.number,
                         std::string(key) + " '" + detail::excerpt(value) + "' is not a number");
    if (*v < 1)
        throw InputError(file, line.number,
                         std::string(key) + " must be at least 1, not " + std::to_string(*v));
    if (*v > Grid::kMaxSide)
        throw InputError(file, line.number,
                         std::string(key) + " " + std::to_string(*v) + " is too large (at most " +
                             std::to_string(Grid::kMaxSide) + ")");
    return static_cast<int>(*v);
}

std::string lower(std::string_view s) {
    std::string r(s);
    for (char& c : r)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return r;
}

}  // namespace

Grid parse_map(std::string_view text, const std::string& file, const MapOptions& options) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 BOM
    const std::vector<Line> lines = detail::split_lines(text);
    if (lines.empty() || std::all_of(lines.begin(), lines.end(),
                                     [](const Line& l) { return detail::is_blank(l.text); }))
        throw InputError(file, 0, "the map file is empty");

    std::optional<int> height, width;
    std::size_t height_line = 0, width_line = 0, type_line = 0;
    std::size_t i = 0;
    bool saw_map = false;
    for (; i < lines.size(); ++i) {
        const Line& line = lines[i];
        std::string_view t = detail::trim(line.text);
        if (t.empty()) continue;
        auto fields = detail::split_whitespace(t);
        std::string key = lower(fields[0]);
        if (key == "map") {
            if (fields.size() != 1)
                throw InputError(file, line.number, "expected the line 'map' to end the header");
            saw_map = true;
            ++i;
            break;
        }
        if (key != "type" && key != "height" && key != "width")
            throw InputError(file, line.number,
                             "unknown header line '" + detail::excerpt(t) +
                                 "' (expected 'type', 'height', 'width' or 'map')");
        if (fields.size() != 2)
            throw InputError(file, line.number,
                             "expected '" + key + " <value>', found '" + detail::excerpt(t) + "'");
        std::size_t& seen = key == "type" ? type_line : key == "height" ? height_line : width_line;
        if (seen != 0)
            throw InputError(
                file, line.number,
                "a second '" + key + "' line (the first is line " + std::to_string(seen) + ")");
        seen = line.number;
        if (key == "height") height = header_size(line, key, fields[1], file);
        if (key == "width") width = header_size(line, key, fields[1], file);
    }
    if (!saw_map)
        throw InputError(file, 0,
                         "no 'map' line: the header (type, height, width) must end "
                         "with a line 'map'");
    const std::size_t map_line = lines[i - 1].number;
    if (!height) throw InputError(file, map_line, "the header has no 'height' line");
    if (!width) throw InputError(file, map_line, "the header has no 'width' line");
    const std::size_t cells = static_cast<std::size_t>(*width) * static_cast<std::size_t>(*height);
    if (cells > Grid::kMaxCells)
        throw InputError(file, std::max(height_line, width_line),
                         "the map is too large: " + std::to_string(*width) + " x " +
                             std::to_string(*height) + " cells (at most " +
                             std::to_string(Grid::kMaxCells) + ")");

    Grid grid(*width, *height);
    // Validate before the blocked set is applied, so a bad option is an invalid_argument.
    grid.set_blocked_set(options.blocked);
    std::string symbols;
    symbols.reserve(cells);
    for (int y = 0; y < *height; ++y, ++i) {
        if (i >= lines.size())
            throw InputError(file, lines.empty() ? 0 : lines.back().number + 1,
                             "expected row " + std::to_string(y + 1) + " of " +
                                 std::to_string(*height) + ", found the end of the file");
        const Line& line = lines[i];
        // Spaces and tabs at the end of a row are not content (docs/input.md).
        std::string_view row = line.text;
        while (!row.empty() && (row.back() == ' ' || row.back() == '\t')) row.remove_suffix(1);
        for (std::size_t x = 0; x < row.size() && x < static_cast<std::size_t>(*width); ++x)
            if (kMapSymbols.find(row[x]) == std::string_view::npos)
                throw InputError(file, line.number,
                                 "unknown map character " + detail::quote_char(row[x]) +
                                     " at x=" + std::to_string(x) + " (expected one of " +
                                     std::string(kMapSymbols) + ")");
        if (row.size() != static_cast<std::size_t>(*width))
            throw InputError(file, line.number,
                             "row " + std::to_string(y + 1) + " has " + std::to_string(row.size()) +
                                 " characters, expected width " + std::to_string(*width));
        symbols.append(row);
    }
    for (; i < lines.size(); ++i)
        if (!detail::is_blank(lines[i].text))
            throw InputError(file, lines[i].number,
                             "more rows than height " + std::to_string(*height));
    for (std::size_t k = 0; k < cells; ++k) grid.set_symbol(grid.cell(k), symbols[k]);
    return grid;
}

std::string read_text_file(const std::filesystem::path& file, std::size_t max_bytes) {
    // Read as a stream, in chunks: a pipe, a FIFO or /dev/stdin has no size to ask for,
    // and an endless or binary source (/dev/zero) is refused at its first NUL byte or
    // at the size limit instead of filling memory.
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec))
        throw InputError(file.string(), 0, "is a directory, not a file");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file.string(), 0, "cannot open file");
    std::string text;
    std::vector<char> chunk(std::size_t{1} << 16);
    while (in) {
        in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
        const auto got = static_cast<std::size_t>(in.gcount());
        if (got == 0) break;
        const std::string_view part(chunk.data(), got);
        if (const std::size_t nul = part.find('\0'); nul != std::string_view::npos) {
            text.append(part.substr(0, nul));
            throw InputError(file.string(), detail::line_of_offset(text, text.size()),
                             "not a text file (a NUL byte)");
        }
        if (text.size() + got > max_bytes)
            throw InputError(file.string(), 0,
                             "is larger than " + std::to_string(max_bytes >> 20) +
                                 " MiB, the limit for this kind of file");
        text.append(part);
    }
    if (in.bad()) throw InputError(file.string(), 0, "cannot read file");
    return text;
}

Grid read_map(const std::filesystem::path& file, const MapOptions& options) {
    return parse_map(read_text_file(file), file.string(), options);
}

std::string write_map(const Grid& grid) {
    std::string out = "type octile\nheight " + std::to_string(grid.height()) + "\nwidth " +
                      std::to_string(grid.width()) + "\nmap\n";
    out.reserve(out.size() + grid.size() + static_cast<std::size_t>(grid.height()));
    for (int y = 0; y < grid.height(); ++y) {
        for (int x = 0; x < grid.width(); ++x) out += grid.symbol({x, y});
        out += '\n';
    }
    return out;
}

}  // namespace mapfv
