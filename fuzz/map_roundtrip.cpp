// Fuzz harness: the two MovingAI .map readers (hocbs::parse_map in src/io and the
// validator's mapfv::parse_map). Input: one byte choosing the blocked set, then the
// map text. Properties:
//  * each reader either throws its typed InputError ("FILE:LINE: message", line within
//    the text) or returns a grid that its writer writes back and that parses again to
//    the same grid (and the second write is the same text: a fixed point);
//  * when both readers accept the text with the same blocked set, they agree on the
//    size and on every cell (free or blocked).
#include <array>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <mapfv/grid.hpp>
#include <mapfv/input_error.hpp>

#include "fuzz_support.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"

namespace {

using hocbs::fuzz::check_input_error;

// Blocked sets to try: the defaults of docs/formats.md, the other tools', none, and one
// the hocbs reader must reject ('X' is no map character; mapfv also rejects '.').
constexpr std::array<const char*, 6> kBlockedSets = {"@OTW", "@T", "@OTWGS", "", "W.", "@X"};

std::string hocbs_text(const hocbs::Grid& g) {
    std::ostringstream out;
    hocbs::write_map(out, g);
    return out.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    hocbs::fuzz::Bytes bytes(data, size);
    const std::string blocked = kBlockedSets[bytes.byte() % kBlockedSets.size()];
    const std::string_view text = bytes.rest();
    const std::string file = "fuzz.map";

    // hocbs reader.
    std::optional<hocbs::Grid> ours;
    try {
        hocbs::MapReadOptions options;
        options.blocked = blocked;
        ours = hocbs::parse_map(text, file, options);
    } catch (const hocbs::InputError& e) {
        check_input_error(e, text, file);
    }
    if (ours) {
        const hocbs::Grid& g = *ours;
        FUZZ_CHECK(g.width() >= 1 && g.height() >= 1 && g.width() <= hocbs::kMaxMapSide &&
                       g.height() <= hocbs::kMaxMapSide,
                   "size out of range");
        int free = 0;
        for (int y = 0; y < g.height(); ++y)
            for (int x = 0; x < g.width(); ++x) free += g.is_free(hocbs::Point{x, y});
        FUZZ_CHECK(free == g.num_free(), "num_free() does not count the free cells");
        // '.' and '@' are free and blocked under the default set.
        const std::string written = hocbs_text(g);
        hocbs::Grid again;
        try {
            again = hocbs::parse_map(written, "written.map");
        } catch (const hocbs::InputError& e) {
            FUZZ_CHECK(false, std::string("written map does not parse: ") + e.what());
        }
        FUZZ_CHECK(again == g, "map round trip changed the grid");
        FUZZ_CHECK(hocbs_text(again) == written, "write(parse(write(g))) != write(g)");
    }

    // mapfv reader (its blocked set must be a subset of "@OTWGS": invalid_argument).
    std::optional<mapfv::Grid> theirs;
    bool bad_option = false;
    try {
        mapfv::MapOptions options;
        options.blocked = blocked;
        theirs = mapfv::parse_map(text, file, options);
    } catch (const mapfv::InputError& e) {
        check_input_error(e, text, file);
    } catch (const std::invalid_argument&) {
        bad_option = true;
    }
    const bool option_ok = blocked.find_first_not_of("@OTWGS") == std::string::npos;
    FUZZ_CHECK(!bad_option || !option_ok, "invalid_argument for a valid blocked set");
    FUZZ_CHECK(!theirs || option_ok, "mapfv accepted an invalid blocked set");
    if (theirs) {
        const mapfv::Grid& g = *theirs;
        const std::string written = mapfv::write_map(g);
        mapfv::Grid again;
        try {
            mapfv::MapOptions options;
            options.blocked = blocked;
            again = mapfv::parse_map(written, "written.map", options);
        } catch (const mapfv::InputError& e) {
            FUZZ_CHECK(false, std::string("written map does not parse (mapfv): ") + e.what());
        }
        FUZZ_CHECK(again.width() == g.width() && again.height() == g.height(), "size changed");
        for (int y = 0; y < g.height(); ++y)
            for (int x = 0; x < g.width(); ++x) {
                FUZZ_CHECK(again.symbol({x, y}) == g.symbol({x, y}), "a map character changed");
                FUZZ_CHECK(again.blocked({x, y}) == g.blocked({x, y}), "blocked-ness changed");
            }
        FUZZ_CHECK(mapfv::write_map(again) == written, "mapfv write is not a fixed point");
    }

    // Both accepted: the same grid.
    if (ours && theirs) {
        FUZZ_CHECK(ours->width() == theirs->width() && ours->height() == theirs->height(),
                   "the readers disagree on the size");
        for (int y = 0; y < ours->height(); ++y)
            for (int x = 0; x < ours->width(); ++x)
                FUZZ_CHECK(ours->is_free(hocbs::Point{x, y}) == theirs->passable({x, y}),
                           "the readers disagree on cell (" + std::to_string(x) + "," +
                               std::to_string(y) + ")");
    }
    return 0;
}
