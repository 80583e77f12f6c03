// Another solver's runs in benchmarks: reading CBSH2-RTC's results CSV and plan into
// a row (its plan judged by the validator), and the side-by-side comparison's counts
// and geometric means.
#include <catch2/catch.hpp>

#include <cmath>

#include "bench/external.hpp"
#include "bench/side_by_side.hpp"
#include "io/input_error.hpp"
#include "support/instances.hpp"

using namespace hocbs;
using namespace hocbs::bench;

namespace {

const std::string kHeader =
    "runtime,#high-level expanded,#high-level generated,#low-level expanded,#low-level "
    "generated,solution cost,"
    "min f value,root g value,root f value,#adopt bypasses,solver name,instance name\n";

Job swap_job() {
    Job job;
    job.suite = "t";
    job.map_name = "swap-2x3";
    job.map_path = test::instance_path("swap-2x3.map");
    job.scen_path = test::instance_path("swap-2x3.scen");
    job.scen = "swap-2x3.scen";
    job.instance = "swap-2x3";
    job.k = 2;
    job.solver = cbsh2rtc_solver_name();
    job.time_limit_s = 10;
    return job;
}

RunRecord run(const std::string& map, const std::string& scen, int k, const std::string& solver,
              bool solved, long long soc, long long nodes, double runtime, long long memory) {
    RunRecord r;
    r.map = map;
    r.scen = scen;
    r.k = k;
    r.solver = solver;
    r.status = solved ? "optimal" : "timeout";
    r.valid = solved ? "1" : "";
    r.soc = solved ? soc : -1;
    r.ct_expanded = nodes;
    r.runtime_s = runtime;
    r.peak_memory_bytes = memory;
    return r;
}

}  // namespace

TEST_CASE("cbsh2rtc_record: a solved run's plan is validated against the instance") {
    const Job job = swap_job();
    // swap-2x3: the two agents swap ends of a 2x3 room (optimum 6), in CBSH2-RTC's
    // format ((row,column) cells).
    const std::string csv = kHeader + "0.002,3,7,40,50,6,6,5,5,0,WDG+GR+GC+T+BP with AStar,x\n";
    const std::string plan_text =
        "Agent 0: (0,0)->(0,1)->(0,2)->\nAgent 1: (0,2)->(1,2)->(1,1)->(1,0)->(0,0)->\n";
    const RunRecord r = cbsh2rtc_record(job, csv, "r.csv", plan_text, "paths.txt");
    CHECK(r.status == "optimal");
    CHECK(r.valid == "1");
    CHECK(r.soc == 6);
    CHECK(r.ct_expanded == 3);
    CHECK(r.ct_generated == 7);
    CHECK(r.ll_expanded == 40);
    CHECK(r.runtime_s == Approx(0.002));
    // The same plan with a claimed cost it does not have is rejected.
    const RunRecord wrong = cbsh2rtc_record(job, kHeader + "0.002,3,7,40,50,5,5,5,5,0,x,x\n",
                                            "r.csv", plan_text, "paths.txt");
    CHECK(wrong.valid == "0");
    CHECK_FALSE(wrong.violation.empty());
}

TEST_CASE(
    "cbsh2rtc_record: no solution is a timeout with its lower bound; bad files name file and "
    "line") {
    const Job job = swap_job();
    const RunRecord t =
        cbsh2rtc_record(job, kHeader + "10.0,99,200,4000,5000,-1,5,5,5,3,x,x\n", "r.csv", "", "p");
    CHECK(t.status == "timeout");
    CHECK(t.lower_bound == 5);
    CHECK(t.ct_expanded == 99);
    const RunRecord no_paths =
        cbsh2rtc_record(job, kHeader + "0.1,1,1,1,1,6,6,6,6,0,x,x\n", "r.csv", "", "p");
    CHECK(no_paths.status == "error");
    auto message = [&](const std::string& csv) {
        try {
            cbsh2rtc_record(job, csv, "r.csv", "", "p");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK_THAT(message(""), Catch::Contains("r.csv") && Catch::Contains("empty"));
    CHECK_THAT(message(kHeader), Catch::Contains("r.csv") && Catch::Contains("no result row"));
    CHECK_THAT(message("runtime,solution cost\n0.1,6\n"),
               Catch::Contains("r.csv:1") && Catch::Contains("#high-level expanded"));
    CHECK_THAT(message(kHeader + "fast,1,1,1,1,6,6,6,6,0,x,x\n"),
               Catch::Contains("r.csv:2") && Catch::Contains("\"runtime\" is \"fast\""));
}

TEST_CASE(
    "compare_solvers: counts per map, SOC agreement and geometric means on the instances both "
    "solve") {
    const std::string A = "CBSH2-RTC", B = "WDG+hrct";
    std::vector<RunRecord> rs = {
        run("m1", "s1", 10, A, true, 100, 4, 0.4, 100),
        run("m1", "s1", 10, B, true, 100, 16, 0.1, 400),
        run("m1", "s2", 10, A, true, 90, 0, 0.0001, 100),
        run("m1", "s2", 10, B, true, 90, 1, 0.0001, 100),
        run("m2", "s1", 20, A, true, 50, 10, 1, 100),
        run("m2", "s1", 20, B, true, 51, 10, 1, 100),
        run("m2", "s2", 20, A, false, 0, 9, 10, 100),
        run("m2", "s2", 20, B, true, 77, 5, 2, 100),
        run("m2", "s3", 20, A, true, 60, 3, 1, 100),
        run("m2", "s3", 20, B, false, 0, 900, 10, 100),
        run("m2", "s4", 20, "other", true, 1, 1, 1, 1),  // another solver: ignored
    };
    const SideBySide s = compare_solvers(rs, A, B);
    REQUIRE(s.maps.size() == 2);
    CHECK(s.maps[0].map == "m1");
    CHECK(s.maps[0].instances == 2);
    CHECK(s.maps[1].instances == 3);
    CHECK(s.maps[1].solved_a == 2);
    CHECK(s.maps[1].solved_b == 2);
    CHECK(s.maps[1].solved_both == 1);
    CHECK(s.instances == 5);
    CHECK(s.solved_both == 3);
    CHECK(s.soc_agree == 2);
    REQUIRE(s.soc_disagree.size() == 1);
    CHECK_THAT(s.soc_disagree[0], Catch::Contains("m2 s1 k=20"));
    REQUIRE(s.only_a.size() == 1);
    CHECK_THAT(s.only_a[0], Catch::StartsWith("m2 s3 k=20"));
    REQUIRE(s.only_b.size() == 1);
    CHECK_THAT(s.only_b[0], Catch::StartsWith("m2 s2 k=20"));
    // Nodes: 16/4, max(1,1)/max(1,0), 10/10 -> (4 * 1 * 1)^(1/3).
    CHECK(s.geomean_nodes_ratio == Approx(std::cbrt(4.0)));
    // Runtime: 0.1/0.4, 1 ms / 1 ms (the floor), 1/1.
    CHECK(s.geomean_runtime_ratio == Approx(std::cbrt(0.25)));
    CHECK(s.geomean_memory_ratio == Approx(std::cbrt(4.0)));
    CHECK(s.max_memory_b == 400);
    const std::string md = side_by_side_markdown(s);
    CHECK_THAT(md, Catch::Contains("| **total** | 5 | **4** | **4** | 3 |"));
    CHECK_THAT(md, Catch::Contains("1 disagree"));
    const std::string csv = side_by_side_csv(rs, A, B);
    CHECK_THAT(csv, Catch::StartsWith("map,scen,k,a_status,a_soc,a_ct_expanded"));
    CHECK_THAT(csv, Catch::Contains("m2,s3,20,solved,60,3,1.0000,100,timeout,-1,900,10.0000,100"));
}
