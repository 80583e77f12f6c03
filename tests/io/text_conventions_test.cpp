// One rule for BOMs, line ends and trailing blanks in both readers (docs/input.md): the
// solver's reader (src/io) and the validator's (validator/, written independently)
// take or refuse each fixture file of tests/io/text/ alike, and read the same instance
// from every file they take. A file named reject-* must be refused by both.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include <mapfv/grid.hpp>
#include <mapfv/input_error.hpp>
#include <mapfv/scenario.hpp>

#include "io/input_error.hpp"
#include "io/movingai.hpp"

using namespace hocbs;
namespace fs = std::filesystem;

namespace {

const fs::path kDir = fs::path(HOCBS_SOURCE_DIR) / "tests" / "io" / "text";

std::vector<fs::path> fixtures(const std::string& extension) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(kDir))
        if (e.path().extension() == extension) out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

bool rejected_by_name(const fs::path& p) { return p.filename().string().rfind("reject-", 0) == 0; }

// The grid as rows of '.' and '@', from either reader.
std::vector<std::string> rows(const Grid& g) {
    std::vector<std::string> out;
    for (int y = 0; y < g.height(); ++y) {
        std::string r;
        for (int x = 0; x < g.width(); ++x) r += g.is_free(Point{x, y}) ? '.' : '@';
        out.push_back(r);
    }
    return out;
}
std::vector<std::string> rows(const mapfv::Grid& g) {
    std::vector<std::string> out;
    for (int y = 0; y < g.height(); ++y) {
        std::string r;
        for (int x = 0; x < g.width(); ++x) r += g.blocked({x, y}) ? '@' : '.';
        out.push_back(r);
    }
    return out;
}

}  // namespace

TEST_CASE(
    "text conventions: both map readers take or refuse each fixture alike, with the same grid") {
    const std::vector<std::string> plain = rows(read_map((kDir / "plain.map").string()));
    const std::vector<fs::path> maps = fixtures(".map");
    REQUIRE(maps.size() >= 10);
    for (const fs::path& file : maps) {
        INFO(file.filename().string());
        std::optional<std::vector<std::string>> ours, theirs;
        std::string our_error, their_error;
        try {
            ours = rows(read_map(file.string()));
        } catch (const InputError& e) {
            our_error = e.what();
        }
        try {
            theirs = rows(mapfv::read_map(file));
        } catch (const mapfv::InputError& e) {
            their_error = e.what();
        }
        INFO("hocbs: " << our_error << "\nmapfv: " << their_error);
        CHECK(ours.has_value() == theirs.has_value());
        CHECK(ours.has_value() == !rejected_by_name(file));
        if (ours && theirs) {
            CHECK(*ours == plain);
            CHECK(*theirs == plain);
        }
        // A refusal names the file, and the line when there is one to name.
        if (!ours) CHECK(our_error.find(file.string()) == 0);
        if (!theirs) CHECK(their_error.find(file.string()) == 0);
    }
}

TEST_CASE(
    "text conventions: both scenario readers take or refuse each fixture alike, with the same "
    "agents") {
    const Grid grid = read_map((kDir / "plain.map").string());
    const mapfv::Grid their_grid = mapfv::read_map(kDir / "plain.map");
    const std::vector<fs::path> scens = fixtures(".scen");
    REQUIRE(scens.size() >= 8);
    for (const fs::path& file : scens) {
        INFO(file.filename().string());
        std::optional<std::vector<ScenRow>> ours;
        std::optional<mapfv::Instance> theirs;
        std::string our_error, their_error;
        try {
            ours = read_scen(file.string(), grid, 2);
        } catch (const InputError& e) {
            our_error = e.what();
        }
        try {
            theirs = mapfv::read_scen(file, their_grid, 2);
        } catch (const mapfv::InputError& e) {
            their_error = e.what();
        }
        INFO("hocbs: " << our_error << "\nmapfv: " << their_error);
        CHECK(ours.has_value() == theirs.has_value());
        CHECK(ours.has_value() == !rejected_by_name(file));
        if (ours && theirs) {
            REQUIRE(ours->size() == 2);
            REQUIRE(theirs->starts.size() == 2);
            for (int a = 0; a < 2; ++a) {
                CHECK((*ours)[a].start.x == theirs->starts[a].x);
                CHECK((*ours)[a].start.y == theirs->starts[a].y);
                CHECK((*ours)[a].goal.x == theirs->goals[a].x);
                CHECK((*ours)[a].goal.y == theirs->goals[a].y);
            }
            CHECK((*ours)[0].start == Point{0, 0});
            CHECK((*ours)[1].goal == Point{0, 2});
        }
    }
}

TEST_CASE("readers: a directory, an endless binary stream and a pipe") {
    CHECK_THROWS_WITH(read_map(kDir.string()), Catch::Contains("is a directory, not a file"));
    CHECK_THROWS_WITH(mapfv::read_map(kDir), Catch::Contains("is a directory, not a file"));
    CHECK_THROWS_WITH(read_map("/dev/zero"), "/dev/zero:1: not a text file (a NUL byte)");
    CHECK_THROWS_WITH(mapfv::read_map("/dev/zero"), "/dev/zero:1: not a text file (a NUL byte)");
    // The NUL is reported at its line.
    CHECK_THROWS_WITH(read_map((kDir / "reject-nul.map").string()),
                      Catch::Contains("reject-nul.map:7: not a text file"));
    CHECK_THROWS_WITH(mapfv::read_map(kDir / "reject-nul.map"),
                      Catch::Contains("reject-nul.map:7: not a text file"));
    // A size limit, checked while reading (so an endless stream cannot fill memory).
    CHECK_THROWS_WITH(read_file((kDir / "plain.map").string(), 10),
                      Catch::Contains("is larger than"));
    CHECK_THROWS_WITH(mapfv::read_text_file(kDir / "plain.map", 10),
                      Catch::Contains("is larger than"));
}
