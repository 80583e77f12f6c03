// Every map of shared/benchmarks and the first scenario of each map parse, with all
// of their agents. Skipped (with a message) where the data is absent.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <map>

#include "io/movingai.hpp"

using namespace hocbs;
namespace fs = std::filesystem;

namespace {

fs::path benchmarks_dir() {
    if (const char* env = std::getenv("HOCBS_BENCHMARKS")) return env;
    return HOCBS_BENCHMARKS;
}

std::vector<fs::path> files_with_extension(const fs::path& dir, const std::string& ext) {
    std::vector<fs::path> out;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (entry.is_regular_file() && entry.path().extension() == ext) out.push_back(entry.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// The map a scenario belongs to: its first row's map column, looked up by file name.
std::string map_name_of(const fs::path& scen) {
    const std::string text = read_file(scen.string());
    const auto first_row = text.find('\n');
    const auto tab1 = text.find('\t', first_row + 1);
    const auto tab2 = text.find('\t', tab1 + 1);
    return text.substr(tab1 + 1, tab2 - tab1 - 1);
}

}  // namespace

TEST_CASE("benchmarks: every map and the first scenario of each map parse") {
    const fs::path dir = benchmarks_dir();
    if (!fs::is_directory(dir)) {
        WARN("SKIPPED: benchmark folder " << dir
                                          << " not found (set HOCBS_BENCHMARKS; data "
                                             "from movingai.com/benchmarks/mapf)");
        return;
    }
    std::map<std::string, fs::path> maps;
    for (const fs::path& p : files_with_extension(dir, ".map")) maps[p.filename().string()] = p;
    REQUIRE(maps.size() >= 14);
    std::map<std::string, fs::path> first_scen;
    for (const fs::path& s : files_with_extension(dir, ".scen")) {
        const std::string m = map_name_of(s);
        if (!first_scen.count(m)) first_scen[m] = s;
    }
    int maps_parsed = 0, scens_parsed = 0;
    for (const auto& [name, path] : maps) {
        INFO("map " << path);
        const Grid grid = read_map(path.string());
        CHECK(grid.num_free() > 0);
        ++maps_parsed;
        auto it = first_scen.find(name);
        if (it == first_scen.end()) continue;
        INFO("scen " << it->second);
        const int rows = count_scen_rows(it->second.string());
        const auto agents = read_scen(it->second.string(), grid, rows);
        CHECK(static_cast<int>(agents.size()) == rows);
        ++scens_parsed;
    }
    CHECK(maps_parsed == static_cast<int>(maps.size()));
    CHECK(scens_parsed >= 14);
}
