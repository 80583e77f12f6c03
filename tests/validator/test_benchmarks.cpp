// Parsing the shared MovingAI benchmark files ($HOCBS_BENCHMARKS); skipped with a
// message when they are absent.
#include <catch2/catch.hpp>
#include <filesystem>

#include "helpers.hpp"

using namespace mapfv;
namespace fs = std::filesystem;

namespace {
bool have_benchmarks() {
    const std::string d = vtest::benchmarks_dir();
    if (d.empty() || !fs::is_directory(fs::path(d) / "movingai" / "maps")) {
        WARN("SKIPPED: no MovingAI benchmarks at HOCBS_BENCHMARKS='" + d + "'");
        return false;
    }
    return true;
}
fs::path bench() { return vtest::benchmarks_dir(); }
}  // namespace

TEST_CASE("every benchmark map parses", "[benchmarks]") {
    if (!have_benchmarks()) return;
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(bench() / "movingai" / "maps")) {
        if (e.path().extension() != ".map") continue;
        INFO(e.path());
        const Grid g = read_map(e.path());
        CHECK(g.num_passable() > 0);
        ++n;
    }
    CHECK(n >= 14);
    const Grid r = read_map(bench() / "movingai/maps/random-32-32-20.map");
    CHECK(r.width() == 32);
    CHECK(r.height() == 32);
    std::size_t trees = 0;
    for (std::size_t c = 0; c < r.size(); ++c) trees += r.symbol(r.cell(c)) == 'T';
    CHECK(trees >= 1);  // a 'T' among the '@'
    MapOptions only_at;
    only_at.blocked = "@";
    CHECK(read_map(bench() / "movingai/maps/random-32-32-20.map", only_at).num_passable() ==
          r.num_passable() + trees);
    const Grid lak = read_map(bench() / "movingai/maps/lak503d.map");
    CHECK(lak.width() == 194);
}

TEST_CASE("Berlin_1_256 has no final newline, and as CRLF it is the same map", "[benchmarks]") {
    if (!have_benchmarks()) return;
    const fs::path berlin = bench() / "movingai/maps/Berlin_1_256.map";
    std::string text = read_text_file(berlin);
    CHECK(text.back() != '\n');
    std::string crlf;
    for (char c : text) {
        if (c == '\n') crlf += '\r';
        crlf += c;
    }
    const Grid a = parse_map(text, "b"), b = parse_map(crlf, "b");
    CHECK(a.width() == 256);
    CHECK(write_map(a) == write_map(b));
}

TEST_CASE("benchmark scenarios parse with all their agents", "[benchmarks]") {
    if (!have_benchmarks()) return;
    const std::vector<std::pair<std::string, std::string>> pairs = {
        {"movingai/maps/random-32-32-20.map", "movingai/scen-random/random-32-32-20-random-1.scen"},
        {"movingai/maps/empty-8-8.map", "movingai/scen-even/empty-8-8-even-1.scen"},
        {"movingai/maps/den520d.map", "movingai/scen-random/den520d-random-1.scen"},
        {"movingai/maps/Berlin_1_256.map", "movingai/scen-random/Berlin_1_256-random-1.scen"},
        {"movingai/maps/lak503d.map", "movingai/scen-cbs2018/lak503dmap-100agents-0.scen"},
        {"warehouse-cbs/10x30-w5/10x30-w5.map",
         "warehouse-cbs/10x30-w5/10x30-w5map-10agents-0.scen"},
    };
    for (const auto& [map, scen] : pairs) {
        INFO(scen);
        const Instance in = read_instance(bench() / map, bench() / scen);
        CHECK(in.num_agents() >= 10);
    }
    CHECK(read_instance(bench() / pairs[0].first, bench() / pairs[0].second).num_agents() == 409);
    CHECK(read_instance(bench() / pairs[4].first, bench() / pairs[4].second, 100).num_agents() ==
          100);
    // A scenario for another map is rejected on its first row.
    CHECK(vtest::input_error([&] {
              read_instance(bench() / "movingai/maps/empty-8-8.map", bench() / pairs[0].second);
          }) == (bench() / pairs[0].second).string() +
                    ":2: the row gives the map size 32x32 but the map is 8x8");
}
