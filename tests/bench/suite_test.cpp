// Suite files: parsing errors name the file and the field; expansion (globs, {k}, {i},
// generated instances, variants through the one table).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "bench/jobs.hpp"
#include "ct/solver_config.hpp"
#include "io/input_error.hpp"

using namespace hocbs;
using namespace hocbs::bench;
namespace fs = std::filesystem;

namespace {

std::string error_of(const std::string& text) {
    try {
        parse_suite(text, "suites/bad.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

fs::path temp_dir(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("hocbs-bench-test-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

const std::string kMinimal = R"({"name": "t", "variants": ["CBS"], "instances": [
  {"map": "m.map", "scen": "s.scen", "agents": [2]}]})";

}  // namespace

TEST_CASE("suite parsing: a minimal suite", "[bench][suite]") {
    const Suite s = parse_suite(kMinimal, "t.json");
    CHECK(s.name == "t");
    CHECK(s.variants == std::vector<std::string>{"CBS"});
    REQUIRE(s.entries.size() == 1);
    CHECK(s.entries[0].agents == std::vector<int>{2});
    CHECK(s.entries[0].base == "benchmarks");
    CHECK(s.time_limit_s == 60);
}

TEST_CASE("suite parsing: errors name the file and the field", "[bench][suite]") {
    CHECK(error_of("{\"name\": \"t\",\n \"variants\": [\"CBS\"],\n \"instances\": [}") ==
          "suites/bad.json:3: invalid JSON: parse error at line 3, column 16: syntax error while "
          "parsing value - "
          "unexpected '}'; expected '[', '{', or a literal");
    CHECK(error_of("[1]") == "suites/bad.json: suite: expected a JSON object, got array");
    CHECK(error_of(R"({"variants": ["CBS"], "instances": []})") ==
          "suites/bad.json: suite: missing field \"name\"");
    CHECK(error_of(R"({"name": "t", "variants": ["CBS"], "instances": [], "time_limit": 5})") ==
          "suites/bad.json: suite: unknown field 'time_limit' (known: description, instances, "
          "memory_limit_mb, "
          "name, notes, seed, time_limit_s, variants)");
    CHECK(error_of(R"({"name": "t", "variants": ["CBS"], "instances": []})") ==
          "suites/bad.json: instances: expected a non-empty list of instance entries");
    CHECK(error_of(R"({"name": "t", "variants": [], "instances": [{}]})") ==
          "suites/bad.json: variants: expected a string or a non-empty list of strings, got []");
    CHECK(error_of(R"({"name": "t", "variants": "CBS", "time_limit_s": -1, "instances": [{}]})") ==
          "suites/bad.json: time_limit_s: expected a positive number, got -1");
    CHECK(
        error_of(R"({"name": "t", "variants": "CBS", "instances": [{"map": "m", "scen": "s"}]})") ==
        "suites/bad.json: instances[0]: missing field \"agents\"");
    CHECK(
        error_of(
            R"({"name": "t", "variants": "CBS", "instances": [{"map": "m", "scen": "s", "agents": [0]}]})") ==
        "suites/bad.json: instances[0].agents[0]: expected an integer >= 1, got 0");
    CHECK(
        error_of(
            R"({"name": "t", "variants": "CBS", "instances": [{"map": "m", "scen": "s{i}", "agents": [1]}]})") ==
        "suites/bad.json: instances[0]: \"scen\" uses {i} but there are no \"indices\"");
    CHECK(
        error_of(
            R"({"name": "t", "variants": "CBS", "instances": [{"generate": "maze", "seeds": [1], "agents": [1]}]})") ==
        "suites/bad.json: instances[0]: unknown generator 'maze' (known: random, empty, warehouse, "
        "corridor)");
    CHECK(
        error_of(
            R"({"name": "t", "variants": "CBS", "instances": [{"generate": "random", "params": {"obstacle": 0.3}, "seeds": [1], "agents": [1]}]})") ==
        "suites/bad.json: instances[0]: random: unknown parameter 'obstacle' (known: agents, "
        "height, obstacles, width)");
    CHECK(
        error_of(
            R"({"name": "t", "variants": "CBS", "instances": [{"generate": "random", "seeds": {"from": 3}, "agents": [1]}]})") ==
        "suites/bad.json: instances[0].seeds: a range needs \"from\" and \"to\"");
}

TEST_CASE("suite expansion: bundled files, globs, {k} and {i}, natural order", "[bench][suite]") {
    const fs::path dir = temp_dir("expand");
    fs::create_directories(dir / "data");
    {
        std::ofstream(dir / "data" / "m.map") << "type octile\nheight 1\nwidth 4\nmap\n....\n";
        for (const char* n : {"s-2-1.scen", "s-2-2.scen", "s-2-10.scen", "s-3-1.scen"})
            std::ofstream(dir / "data" / n)
                << "version 1\n0\tm.map\t4\t1\t0\t0\t3\t0\t3\n1\tm.map\t4\t1\t3\t0\t0\t0\t3\n";
    }
    const std::string text = R"({"name": "x", "variants": ["CBS", "ICBS"], "instances": [
      {"base": "suite", "map": "data/m.map", "scen": "data/s-{k}-*.scen", "agents": [2]},
      {"base": "suite", "map": "data/m.map", "scen": "data/s-2-{i}.scen", "indices": {"from": 1, "to": 2}, "agents": [1], "max_files": 1}]})";
    std::ofstream(dir / "x.json") << text;
    const Suite s = read_suite((dir / "x.json").string());
    ExpandOptions opts;
    opts.work_dir = dir / "work";
    const std::vector<Job> jobs = expand_suite(s, opts);
    std::vector<std::string> keys;
    for (const Job& j : jobs) keys.push_back(j.key());
    CHECK(keys == std::vector<std::string>{"m|data/s-2-1.scen|2|CBS", "m|data/s-2-1.scen|2|ICBS",
                                           "m|data/s-2-2.scen|2|CBS", "m|data/s-2-2.scen|2|ICBS",
                                           "m|data/s-2-10.scen|2|CBS", "m|data/s-2-10.scen|2|ICBS",
                                           "m|data/s-2-1.scen|1|CBS", "m|data/s-2-1.scen|1|ICBS",
                                           "m|data/s-2-2.scen|1|CBS", "m|data/s-2-2.scen|1|ICBS"});
    CHECK(jobs[0].instance == "s-2-1");
    CHECK(jobs[0].map_path == (dir / "data/m.map").string());

    // Too few agents in a scenario, a glob without matches, a missing benchmark folder.
    Suite too_many = s;
    too_many.entries.resize(1);
    too_many.entries[0].agents = {3};
    CHECK_THROWS_WITH(expand_suite(too_many, opts),
                      Catch::Contains("has 2 agents, fewer than k = 3"));
    Suite no_match = s;
    no_match.entries.resize(1);
    no_match.entries[0].scen = {"data/none-*.scen"};
    CHECK_THROWS_WITH(
        expand_suite(no_match, opts),
        Catch::StartsWith((dir / "x.json").string() + ": instances[0].scen: no file matches"));
    Suite no_root = s;
    no_root.entries[0].base = "benchmarks";
    ExpandOptions missing = opts;
    missing.benchmarks_root = dir / "nowhere";
    CHECK_THROWS_WITH(expand_suite(no_root, missing),
                      Catch::Contains("the benchmark folder does not exist") &&
                          Catch::Contains("HOCBS_BENCHMARKS") && Catch::Contains("movingai.com"));
    fs::remove_all(dir);
}

TEST_CASE("suite expansion: variants come from the one table", "[bench][suite]") {
    const fs::path dir = temp_dir("variants");
    std::ofstream(dir / "m.map") << "type octile\nheight 1\nwidth 4\nmap\n....\n";
    std::ofstream(dir / "s.scen") << "version 1\n0\tm.map\t4\t1\t0\t0\t3\t0\t3\n";
    Suite s = parse_suite(R"({"name": "v", "variants": "all", "instances": [
      {"base": "suite", "map": "m.map", "scen": "s.scen", "agents": [1]}]})",
                          (dir / "v.json").string());
    ExpandOptions opts;
    opts.work_dir = dir / "work";
    std::vector<std::string> solvers;
    for (const Job& j : expand_suite(s, opts)) solvers.push_back(j.solver);
    CHECK(solvers == variant_names());

    ExpandOptions only = opts;
    only.variants_override = {"ICBS"};
    const std::vector<Job> one = expand_suite(s, only);
    REQUIRE(one.size() == 1);
    CHECK(one[0].solver == "ICBS");
    s.variants = {"CBS", "NOT-A-VARIANT"};
    CHECK_THROWS_WITH(expand_suite(s, opts),
                      Catch::Contains("variant 'NOT-A-VARIANT' is not available in this build") &&
                          Catch::Contains("--skip-unavailable"));
    opts.skip_unavailable_variants = true;
    std::vector<std::string> warnings;
    CHECK(expand_suite(s, opts, &warnings).size() == 1);
    CHECK(warnings.size() == 1);
    fs::remove_all(dir);
}

TEST_CASE("suite expansion: generated instances are written once per seed", "[bench][suite]") {
    const fs::path dir = temp_dir("generated");
    const Suite s = parse_suite(R"({"name": "g", "variants": ["CBS"], "instances": [
      {"generate": "random", "params": {"width": 8, "height": 8, "obstacles": 0.2}, "seeds": {"from": 1, "to": 2}, "agents": [2, 4]}]})",
                                (dir / "g.json").string());
    ExpandOptions opts;
    opts.work_dir = dir / "work";
    const std::vector<Job> jobs = expand_suite(s, opts);
    REQUIRE(jobs.size() == 4);
    CHECK(jobs[0].instance == "random-8x8-o20-k4-s1");
    CHECK(jobs[0].k == 2);
    CHECK(jobs[1].k == 4);
    CHECK(jobs[0].scen == "g/random-8x8-o20-k4-s1.scen");
    CHECK(fs::exists(dir / "work/g/random-8x8-o20-k4-s1.map"));
    CHECK(fs::exists(dir / "work/g/random-8x8-o20-k4-s2.scen"));
    // Expanding again gives the same files (deterministic) and the same jobs.
    const std::vector<Job> again = expand_suite(s, opts);
    CHECK(again.size() == jobs.size());
    fs::remove_all(dir);
}

TEST_CASE("the shipped suites parse", "[bench][suite]") {
    const fs::path dir = fs::path(HOCBS_SOURCE_DIR) / "instances" / "suites";
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() != ".json") continue;
        INFO(e.path());
        CHECK_NOTHROW(read_suite(e.path().string()));
        ++n;
    }
    CHECK(n >= 6);
}
