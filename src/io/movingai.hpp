// Readers and writers for MovingAI .map (Sturtevant 2012) and .scen (Stern et al.
// 2019) files, tolerant of the quirks listed in docs/formats.md and strict
// about everything else: bad input raises InputError with file:line.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "core/grid.hpp"
#include "core/instance.hpp"

namespace hocbs {

struct MapReadOptions {
    // Which of the known map characters (". G S @ O T W") are obstacles. The default
    // follows the MovingAI page; CBSH2-RTC/EECBS block all but '.' ("@OTWGS"),
    // MAPF Tracker and lacam block only "@T".
    std::string blocked = "@OTW";
};

// Largest accepted map side and cell count (bigger headers are taken as garbled).
inline constexpr int kMaxMapSide = 1 << 16;  // as the validator (mapfv::Grid::kMaxSide)
inline constexpr long long kMaxMapCells = 1LL << 26;

Grid parse_map(std::string_view text, const std::string& file_name,
               const MapReadOptions& options = {});
Grid read_map(const std::string& path, const MapReadOptions& options = {});

// One row of a .scen file.
struct ScenRow {
    int line = 0;  // 1-based line in the file
    int bucket = 0;
    std::string map_name;
    int map_width = 0;
    int map_height = 0;
    Point start;
    Point goal;
    double optimal_length = 0;
};

// The first k rows of a scenario, checked against the grid (bounds, free cells,
// distinct starts and goals, matching map size). Rows after the k-th are not read.
std::vector<ScenRow> parse_scen(std::string_view text, const std::string& file_name,
                                const Grid& grid, int k);
std::vector<ScenRow> read_scen(const std::string& path, const Grid& grid, int k);

// Map + first k agents of the scenario.
Instance read_instance(const std::string& map_path, const std::string& scen_path, int k,
                       const MapReadOptions& options = {});

// Number of agent rows in a scenario file (for "all agents" defaults); throws
// InputError if it cannot be opened or has no version header.
int count_scen_rows(const std::string& path);

// Writers. The map is written with '.' and '@'; the scen with bucket 0, the given map
// name and the BFS distance as column 9.
void write_map(std::ostream& out, const Grid& grid);
void write_scen(std::ostream& out, const Instance& instance, const std::string& map_name);
// Both files at once (creates or overwrites exactly these two paths), each written
// under a temporary name and renamed into place: complete files or none.
void write_instance(const Instance& instance, const std::string& map_path,
                    const std::string& scen_path);

// The largest text file the readers take (maps of kMaxMapCells fit), in bytes.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{256} << 20;

// Reads a whole file as a stream (so pipes, FIFOs and /dev/stdin work). Throws
// InputError(path, 0, ...) when it cannot be opened or read, is a directory or is
// larger than max_bytes, and InputError(path, line, ...) at the first NUL byte
// (not a text file). The text conventions (BOM, CRLF, trailing blanks) are the
// parsers': docs/input.md.
std::string read_file(const std::string& path, std::size_t max_bytes = kMaxTextFileBytes);

}  // namespace hocbs
