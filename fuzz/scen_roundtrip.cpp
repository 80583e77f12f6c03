// Fuzz harness: the two MovingAI .scen readers (hocbs::parse_scen, mapfv::parse_scen)
// on a fixed map. Input: one byte (bit 7: which map; bits 0-3: k - 1; bit 6: mapfv
// reads all rows instead of k), then the scenario text. Properties:
//  * each reader throws its typed InputError or returns k rows/agents whose starts
//    and goals are in bounds, free and pairwise distinct;
//  * hocbs: the rows written back with every field (bucket, map name, size, cells,
//    optimal length) parse to the same rows; the instance written by write_scen
//    parses to the same starts and goals, with the BFS distance as column 9;
//  * mapfv: write_scen parses back to the same agents;
//  * both accepted: the same agents; and the two writers write the same text.
#include <cinttypes>
#include <cmath>
#include <cstring>
#include <optional>
#include <set>
#include <sstream>

#include <mapfv/grid.hpp>
#include <mapfv/input_error.hpp>
#include <mapfv/scenario.hpp>

#include "core/distance_table.hpp"
#include "fuzz_support.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"

namespace {

using hocbs::fuzz::check_input_error;

constexpr const char* kMaps[2] = {
    "type octile\nheight 6\nwidth 8\nmap\n"
    "........\n"
    ".@@..T..\n"
    ".@...W..\n"
    "....O...\n"
    ".G.S....\n"
    "@......@\n",
    "type octile\nheight 1\nwidth 3\nmap\n...\n",
};

bool same_double(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return a == b;
}

// Every field of the rows, tab-separated, the optimal length with full precision.
std::string write_rows(const std::vector<hocbs::ScenRow>& rows) {
    std::string out = "version 1\n";
    for (const hocbs::ScenRow& r : rows) {
        char length[64];
        std::snprintf(length, sizeof length, "%.17g", r.optimal_length);
        out += std::to_string(r.bucket) + "\t" + r.map_name + "\t" + std::to_string(r.map_width) +
               "\t" + std::to_string(r.map_height) + "\t" + std::to_string(r.start.x) + "\t" +
               std::to_string(r.start.y) + "\t" + std::to_string(r.goal.x) + "\t" +
               std::to_string(r.goal.y) + "\t" + length + "\n";
    }
    return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    hocbs::fuzz::Bytes bytes(data, size);
    const std::uint8_t mode = bytes.byte();
    const char* map_text = kMaps[mode >> 7];
    const int k = 1 + (mode & 0x0f);
    const bool mapfv_all_rows = (mode & 0x40) != 0;
    const std::string_view text = bytes.rest();
    const std::string file = "fuzz.scen";

    const hocbs::Grid grid = hocbs::parse_map(map_text, "fixed.map");
    const mapfv::Grid mgrid = mapfv::parse_map(map_text, "fixed.map");

    // hocbs reader.
    std::optional<std::vector<hocbs::ScenRow>> rows;
    try {
        rows = hocbs::parse_scen(text, file, grid, k);
    } catch (const hocbs::InputError& e) {
        check_input_error(e, text, file);
    }
    hocbs::Instance inst;
    inst.grid = grid;
    if (rows) {
        FUZZ_CHECK(static_cast<int>(rows->size()) == k, "not k rows");
        std::set<hocbs::Cell> starts, goals;
        for (const hocbs::ScenRow& r : *rows) {
            FUZZ_CHECK(grid.is_free(r.start) && grid.is_free(r.goal), "a start or goal not free");
            FUZZ_CHECK(r.map_width == grid.width() && r.map_height == grid.height(), "map size");
            FUZZ_CHECK(starts.insert(grid.cell(r.start)).second, "duplicate start accepted");
            FUZZ_CHECK(goals.insert(grid.cell(r.goal)).second, "duplicate goal accepted");
            inst.starts.push_back(grid.cell(r.start));
            inst.goals.push_back(grid.cell(r.goal));
        }
        FUZZ_CHECK(inst.structural_problem().empty(), inst.structural_problem());

        // Every field round-trips.
        const std::string all_fields = write_rows(*rows);
        std::vector<hocbs::ScenRow> again;
        try {
            again = hocbs::parse_scen(all_fields, "rows.scen", grid, k);
        } catch (const hocbs::InputError& e) {
            FUZZ_CHECK(false, std::string("the rows written back do not parse: ") + e.what() +
                                  "\n" + all_fields);
        }
        for (std::size_t i = 0; i < rows->size(); ++i) {
            const hocbs::ScenRow &a = (*rows)[i], &b = again[i];
            FUZZ_CHECK(a.bucket == b.bucket && a.map_name == b.map_name &&
                           a.map_width == b.map_width && a.map_height == b.map_height &&
                           a.start == b.start && a.goal == b.goal &&
                           same_double(a.optimal_length, b.optimal_length),
                       "row " + std::to_string(i) + " changed in the round trip:\n" + all_fields);
        }

        // write_scen: same agents, the BFS distance as optimal length.
        std::ostringstream out;
        hocbs::write_scen(out, inst, "fixed.map");
        std::vector<hocbs::ScenRow> written;
        try {
            written = hocbs::parse_scen(out.str(), "written.scen", grid, k);
        } catch (const hocbs::InputError& e) {
            FUZZ_CHECK(false, std::string("write_scen output does not parse: ") + e.what());
        }
        const hocbs::DistanceTable dist(inst);
        for (int a = 0; a < k; ++a) {
            FUZZ_CHECK(grid.cell(written[a].start) == inst.starts[a] &&
                           grid.cell(written[a].goal) == inst.goals[a],
                       "write_scen round trip changed agent " + std::to_string(a));
            FUZZ_CHECK(written[a].map_name == "fixed.map" && written[a].bucket == 0,
                       "write_scen name/bucket");
            const int d = dist.start_distance(a);
            FUZZ_CHECK(
                written[a].optimal_length == (d >= hocbs::DistanceTable::kUnreachable ? 0 : d),
                "write_scen column 9 is not the BFS distance");
        }
    }

    // mapfv reader.
    std::optional<mapfv::Instance> minst;
    const std::optional<std::size_t> mk =
        mapfv_all_rows ? std::nullopt : std::optional<std::size_t>(static_cast<std::size_t>(k));
    try {
        minst = mapfv::parse_scen(text, file, mgrid, mk);
    } catch (const mapfv::InputError& e) {
        check_input_error(e, text, file);
    }
    if (minst) {
        FUZZ_CHECK(!mk || minst->num_agents() == *mk, "mapfv: not k agents");
        try {
            mapfv::require_well_formed(*minst);
        } catch (const mapfv::InputError& e) {
            FUZZ_CHECK(false, std::string("mapfv accepted a malformed scenario: ") + e.what());
        }
        const std::string written = mapfv::write_scen(*minst, "fixed.map");
        mapfv::Instance again;
        try {
            again = mapfv::parse_scen(written, "written.scen", mgrid, mk);
        } catch (const mapfv::InputError& e) {
            FUZZ_CHECK(false, std::string("mapfv write_scen output does not parse: ") + e.what());
        }
        FUZZ_CHECK(again.starts == minst->starts && again.goals == minst->goals,
                   "mapfv scen round trip changed the agents");
    }

    // Both accepted the same k rows: the same agents, and the writers agree.
    if (rows && minst && !mapfv_all_rows) {
        for (int a = 0; a < k; ++a) {
            const hocbs::Point s = grid.point(inst.starts[a]), g = grid.point(inst.goals[a]);
            FUZZ_CHECK(minst->starts[a] == (mapfv::Cell{s.x, s.y}) &&
                           minst->goals[a] == (mapfv::Cell{g.x, g.y}),
                       "the readers disagree on agent " + std::to_string(a));
        }
        std::ostringstream out;
        hocbs::write_scen(out, inst, "fixed.map");
        FUZZ_CHECK(out.str() == mapfv::write_scen(*minst, "fixed.map"),
                   "the two scen writers differ:\n" + out.str() + "---\n" +
                       mapfv::write_scen(*minst, "fixed.map"));
    }
    return 0;
}
