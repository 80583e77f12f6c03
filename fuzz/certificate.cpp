// Fuzz harness: mapf-certify's checker (mapfv::cert::certify) on arbitrary bytes as a
// certificate for fixed tiny instances (those of tests/validator/data/cert/, byte for
// byte; the one whose map digest the input names, else the first). Properties: no
// crash and no other exception than the typed InputError (with FILE:LINE: message and
// a line within the text); a verdict otherwise; never "verified" for a claim above the
// exact oracle's optimum (nor an optimal claim other than the optimum, nor any optimal
// claim for the infeasible instance); a verified bound at least the claim.
#include <optional>
#include <string>
#include <vector>

#include <mapfv/certify.hpp>
#include <mapfv/certify/sha256.hpp>
#include <mapfv/grid.hpp>
#include <mapfv/input_error.hpp>
#include <mapfv/oracle.hpp>
#include <mapfv/scenario.hpp>

#include "fuzz_support.hpp"

namespace {

struct FixedInstance {
    std::string name, map, scen;
    std::size_t k;
    std::string map_sha256;
    std::optional<std::int64_t> optimum;  // nullopt: infeasible
};

std::string map_text(int h, int w, const std::vector<std::string>& rows) {
    std::string t =
        "type octile\nheight " + std::to_string(h) + "\nwidth " + std::to_string(w) + "\nmap\n";
    for (const auto& r : rows) t += r + "\n";
    return t;
}

std::string scen_text(const std::string& map, int w, int h,
                      const std::vector<std::vector<int>>& rows) {
    std::string t = "version 1\n";
    for (const auto& r : rows) {
        t += "0\t" + map + "\t" + std::to_string(w) + "\t" + std::to_string(h);
        for (int v : r) t += "\t" + std::to_string(v);
        t += "\n";
    }
    return t;
}

const std::vector<FixedInstance>& instances() {
    static const std::vector<FixedInstance> all = [] {
        std::vector<FixedInstance> v;
        auto add = [&](std::string name, int h, int w, std::vector<std::string> rows,
                       std::vector<std::vector<int>> agents) {
            FixedInstance f;
            f.name = name;
            f.map = map_text(h, w, rows);
            f.scen = scen_text(name + ".map", w, h, agents);
            f.k = agents.size();
            f.map_sha256 = mapfv::cert::sha256_hex(f.map);
            const mapfv::Grid g = mapfv::parse_map(f.map, name + ".map");
            const mapfv::Instance in = mapfv::parse_scen(f.scen, name + ".scen", g, f.k);
            const mapfv::OracleResult r = mapfv::solve_optimal(in);
            if (r.status == mapfv::OracleStatus::optimal)
                f.optimum = r.soc;
            else
                FUZZ_CHECK(r.status == mapfv::OracleStatus::infeasible, "oracle: " + r.message);
            v.push_back(std::move(f));
        };
        add("swap", 2, 3, {"...", "..."}, {{0, 0, 2, 0, 2}, {2, 0, 0, 0, 2}});
        add("corridor", 2, 4, {"....", "@@.@"}, {{0, 0, 3, 0, 3}, {2, 0, 0, 0, 2}});
        add("target", 2, 3, {"...", "@.@"}, {{0, 0, 2, 0, 2}, {1, 1, 1, 0, 1}});
        add("tcorr", 3, 7, {"..@@@..", ".......", "..@@@.."}, {{0, 1, 6, 1, 6}, {6, 0, 3, 1, 4}});
        add("grid4", 4, 4, {"....", "....", "....", "...."}, {{0, 1, 3, 2, 4}, {1, 0, 2, 3, 4}});
        add("grid3", 3, 3, {"...", "...", "..."},
            {{0, 0, 2, 0, 2}, {2, 0, 0, 0, 2}, {0, 2, 2, 2, 2}});
        add("row5", 2, 5, {".....", ".@@@."}, {{1, 0, 4, 1, 4}, {3, 0, 0, 1, 4}});
        return v;
    }();
    return all;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const auto& all = instances();
    const FixedInstance* inst = &all.front();
    for (const auto& f : all)
        if (text.find(f.map_sha256) != std::string::npos) inst = &f;
    mapfv::cert::CertifyOptions options;  // small limits: every input runs in milliseconds
    options.max_time = 2000;
    options.max_work = 3'000'000;
    options.max_work_per_search = 300'000;
    options.max_cover_work = 10'000;
    mapfv::cert::CertifyResult r;
    try {
        r = mapfv::cert::certify(text, "fuzz.jsonl", inst->map, inst->name + ".map", inst->scen,
                                 inst->name + ".scen", inst->k, options);
    } catch (const mapfv::InputError& e) {
        hocbs::fuzz::check_input_error(e, text, "fuzz.jsonl");
        return 0;
    }
    const std::string ctx = "instance " + inst->name + ": " + r.summary();
    if (!r.verified()) {
        FUZZ_CHECK(!r.flaw.message.empty(), "a rejection without a message");
        FUZZ_CHECK(r.summary().rfind("rejected: ", 0) == 0, ctx);
        return 0;
    }
    if (!inst->optimum) {
        FUZZ_CHECK(!r.optimal, "an optimal claim verified for an infeasible instance\n" + ctx);
    } else {
        FUZZ_CHECK(r.value <= *inst->optimum, "verified a claim above the optimum " +
                                                  std::to_string(*inst->optimum) + "\n" + ctx);
        if (r.optimal) FUZZ_CHECK(r.value == *inst->optimum, "verified a wrong optimum\n" + ctx);
    }
    FUZZ_CHECK(!r.bound || *r.bound >= r.value, "verified with a bound below the claim\n" + ctx);
    return 0;
}
