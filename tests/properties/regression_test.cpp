// The counterexamples kept under instances/regression/ (listed in regressions.json):
// every safe variant returns the oracle's optimum on each, and the variant that
// failed on it still fails the way it did (so the case keeps its teeth).
#include <catch2/catch.hpp>

#include <fstream>

#include <nlohmann/json.hpp>

#include "audit/validation.hpp"
#include "cbs/search.hpp"
#include "io/movingai.hpp"

using namespace hocbs;

TEST_CASE("regressions: the kept counterexamples (instances/regression/)") {
    const std::string dir = std::string(HOCBS_SOURCE_DIR) + "/instances/regression/";
    std::ifstream in(dir + "regressions.json");
    REQUIRE(in);
    const nlohmann::json manifest = nlohmann::json::parse(in);
    REQUIRE(!manifest.at("cases").empty());
    for (const nlohmann::json& c : manifest.at("cases")) {
        const std::string map = c.at("map");
        INFO(map);
        const Instance inst = read_instance(dir + map, dir + c.at("scen").get<std::string>(),
                                            c.at("agents").get<int>());
        const mapfv::OracleResult oracle = mapfv::solve_optimal(to_mapfv(inst));
        REQUIRE(oracle.status == mapfv::OracleStatus::optimal);
        CHECK(oracle.soc == c.at("optimum").get<long long>());
        Limits limits;
        limits.node_limit = 1000;
        for (const std::string& v : variant_names()) {
            INFO(v);
            const Result r = solve(inst, *config_from_name(v), limits);
            REQUIRE(r.status == SolveStatus::kOptimal);
            CHECK(r.soc == oracle.soc);
            CHECK(validate_result(inst, r).valid());
        }
        const std::string failing = c.at("failing_variant");
        INFO(failing);
        const Result bad = solve(inst, *config_from_name(failing), limits);
        if (c.at("failure") == "suboptimal") {
            REQUIRE(bad.status == SolveStatus::kOptimal);
            CHECK(bad.soc == c.at("failing_soc").get<long long>());
            CHECK(bad.soc > oracle.soc);
        } else {
            CHECK(c.at("failure") == "incomplete");
            CHECK(bad.status == SolveStatus::kNodeLimit);
        }
    }
}
