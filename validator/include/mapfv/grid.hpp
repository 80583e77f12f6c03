// The 4-connected grid of a MovingAI .map file, and its reader and writer.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mapfv/cell.hpp"

namespace mapfv {

/// The characters a MovingAI map may contain: free ". G S", special "@ O T W".
inline constexpr std::string_view kMapSymbols = ".GS@OTW";

struct MapOptions {
    /// Which map characters are blocked; the others of kMapSymbols are free.
    /// Default "@OTW" (docs/formats.md); "@T" matches MAPF Tracker/lacam, "@OTWGS"
    /// (everything but '.') matches CBSH2-RTC/EECBS. Must be a subset of "@OTWGS".
    std::string blocked = "@OTW";
};

class Grid {
  public:
    /// Largest accepted width or height, and largest number of cells.
    static constexpr int kMaxSide = 65536;
    static constexpr std::size_t kMaxCells = std::size_t{1} << 26;

    Grid() = default;
    /// An all-free width x height grid. Requires 1 <= width, height <= kMaxSide.
    Grid(int width, int height);
    /// A grid from rows of map characters, e.g. {"...", ".@."}. Throws InputError
    /// (file "<rows>") on unknown characters or ragged rows.
    static Grid from_rows(const std::vector<std::string>& rows, const MapOptions& options = {});

    int width() const noexcept { return width_; }
    int height() const noexcept { return height_; }
    std::size_t size() const noexcept { return symbols_.size(); }

    bool in_bounds(Cell c) const noexcept {
        return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
    }
    /// Requires in_bounds(c).
    bool blocked(Cell c) const noexcept { return blocked_[index(c)] != 0; }
    /// In bounds and not blocked.
    bool passable(Cell c) const noexcept { return in_bounds(c) && !blocked(c); }
    /// The map character at c (requires in_bounds(c)).
    char symbol(Cell c) const noexcept { return symbols_[index(c)]; }
    /// Sets the character at c ('.' free or one of "@OTWGS") and re-derives blocked-ness.
    void set_symbol(Cell c, char symbol);

    /// Dense index y * width + x (requires in_bounds(c)), and back.
    std::size_t index(Cell c) const noexcept {
        return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
               static_cast<std::size_t>(c.x);
    }
    Cell cell(std::size_t index) const noexcept {
        return {static_cast<int>(index % static_cast<std::size_t>(width_)),
                static_cast<int>(index / static_cast<std::size_t>(width_))};
    }
    std::size_t num_passable() const noexcept;
    /// Re-derives which cells are blocked from another blocked set (see MapOptions);
    /// throws std::invalid_argument if it is not a subset of "@OTWGS".
    void set_blocked_set(const std::string& blocked);
    const std::string& blocked_set() const noexcept { return blocked_set_; }

  private:
    int width_ = 0;
    int height_ = 0;
    std::string symbols_;
    std::vector<std::uint8_t> blocked_;
    std::string blocked_set_ = "@OTW";
    std::array<bool, 256> is_blocked_symbol_{};
};

/// The blocked set of CBSH2-RTC and EECBS: every map character but '.'.
inline constexpr std::string_view kCbshBlocked = "@OTWGS";

/// The cells of one map character.
struct SymbolCount {
    char symbol = '.';
    std::size_t cells = 0;
    bool operator==(const SymbolCount&) const = default;
};

/// The cells whose status (blocked or free) differs between the grid's blocked set and
/// `other`, counted per map character in kMapSymbols order; characters without such
/// cells are left out. E.g. a map with 3 'S' cells and 1 'G' cell, blocked set "@OTW",
/// other kCbshBlocked: {{'G', 1}, {'S', 3}}. Linear in the map size. Throws
/// std::invalid_argument if `other` is not a subset of "@OTWGS".
std::vector<SymbolCount> cells_blocked_differently(const Grid& grid, std::string_view other);

/// The cells counted, in all.
std::size_t total_cells(const std::vector<SymbolCount>& counts);
/// The counts in words: "1 'G', 2 'S'".
std::string describe(const std::vector<SymbolCount>& counts);

/// Parses MovingAI .map text. Tolerates CRLF, a missing final newline, header lines
/// (type, height, width) in any order, a missing "type" line and blank lines after
/// the last row. Throws InputError with file:line for a missing/garbled header, a
/// height or width that is not a number, 0 or over Grid::kMaxSide (or too many
/// cells), unknown characters, rows of the wrong length, too few or too many rows.
/// Throws std::invalid_argument if options.blocked is not a subset of "@OTWGS".
Grid parse_map(std::string_view text, const std::string& file_name, const MapOptions& options = {});
/// Reads and parses a .map file (InputError "FILE: cannot open file" if unreadable).
Grid read_map(const std::filesystem::path& file, const MapOptions& options = {});
/// "type octile\nheight H\nwidth W\nmap\n" and the rows with the grid's characters.
std::string write_map(const Grid& grid);

/// The largest file the readers take by default, in bytes (maps of kMaxCells fit).
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{256} << 20;

/// Reads a whole file into a string, as a stream (pipes, FIFOs and /dev/stdin work).
/// InputError (line 0) if it cannot be opened or read, is a directory or is larger
/// than max_bytes; InputError at the line of the first NUL byte (not a text file).
std::string read_text_file(const std::filesystem::path& file,
                           std::size_t max_bytes = kMaxTextFileBytes);

}  // namespace mapfv
