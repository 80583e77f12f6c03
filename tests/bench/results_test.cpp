// The results CSV: round trips, quoting, strict reading, merging; and run_jobs with
// several processes on bundled instances (every solved plan validated).
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <sstream>

#include "bench/distribute.hpp"
#include "bench/results.hpp"
#include "bench/runner.hpp"
#include "ct/solver_config.hpp"
#include "io/input_error.hpp"
#include "process/subprocess.hpp"

using namespace hocbs;
using namespace hocbs::bench;

namespace {

RunRecord sample() {
    RunRecord r;
    r.suite = "smoke";
    r.map = "lak503d";
    r.scen = "movingai/scen-cbs2018/lak503dmap-30agents-0.scen";
    r.instance = "lak503dmap-30agents-0";
    r.k = 30;
    r.solver = "WDG+h";
    r.status = "optimal";
    r.valid = "1";
    r.soc = 1234;
    r.makespan = 99;
    r.lower_bound = 1234;
    r.runtime_s = 0.125;
    r.ct_expanded = 7;
    r.ct_generated = 15;
    r.ll_expanded = 100000;
    r.ll_calls = 44;
    r.classified[2] = 3;
    r.split_on[5] = 2;
    r.peak_memory_bytes = 1 << 20;
    r.time_limit_s = 10;
    r.host = "node1";
    return r;
}

bool equal(const RunRecord& a, const RunRecord& b) { return csv_row(a) == csv_row(b); }

std::string text_of(const std::vector<RunRecord>& rs) {
    std::ostringstream out;
    write_results(out, rs);
    return out.str();
}

}  // namespace

TEST_CASE("results CSV: the header names every conflict class", "[bench][csv]") {
    const std::string h = csv_header();
    CHECK(h.rfind("suite,map,scen,instance,k,solver,status,valid,violation,soc,", 0) == 0);
    for (int c = 0; c < kNumConflictClasses; ++c) {
        std::string name = to_string(static_cast<ConflictClass>(c));
        std::replace(name.begin(), name.end(), '-', '_');
        CHECK(h.find("split_on_" + name) != std::string::npos);
        CHECK(h.find("classified_" + name) != std::string::npos);
    }
    CHECK(h.find("peak_memory_bytes") != std::string::npos);
}

TEST_CASE("results CSV: round trip, with fields that need quoting", "[bench][csv]") {
    RunRecord r = sample();
    RunRecord q = sample();
    q.solver = "WDG";
    q.status = "infeasible";
    q.valid = "";
    q.reason = "agent 3's goal, \"(4,5)\", is unreachable\nfrom its start";
    q.runtime_s = 1.0 / 3.0;
    const std::vector<RunRecord> rows = {r, q};
    const std::vector<RunRecord> back = parse_results(text_of(rows), "r.csv");
    REQUIRE(back.size() == 2);
    CHECK(equal(back[0], r));
    CHECK(equal(back[1], q));
    CHECK(back[1].reason == q.reason);
    CHECK(back[1].runtime_s == q.runtime_s);  // shortest round-trip formatting
}

TEST_CASE("results CSV: round trip as a property", "[bench][csv][property]") {
    rc::prop(
        "any strings and numbers survive",
        [](const std::string& reason, const std::string& violation, long long soc, double runtime) {
            RC_PRE(std::isfinite(runtime));
            RunRecord r = sample();
            r.reason = reason;
            r.violation = violation;
            r.soc = soc;
            r.runtime_s = runtime;
            const std::vector<RunRecord> back = parse_results(text_of({r}), "p.csv");
            RC_ASSERT(back.size() == 1u);
            RC_ASSERT(back[0].reason == reason);
            RC_ASSERT(back[0].violation == violation);
            RC_ASSERT(back[0].soc == soc);
            RC_ASSERT(back[0].runtime_s == runtime);
        });
}

TEST_CASE("results CSV: columns are found by name; bad files are rejected with the line",
          "[bench][csv]") {
    const auto rows = parse_results(
        "k,solver,status,map,scen,suite,extra\n3,CBS,timeout,m,s.scen,x,zzz\n", "o.csv");
    REQUIRE(rows.size() == 1);
    CHECK(rows[0].k == 3);
    CHECK(rows[0].status == "timeout");
    CHECK(rows[0].soc == -1);
    CHECK_THROWS_WITH(parse_results("", "e.csv"),
                      "e.csv:1: empty results file: expected a CSV header");
    CHECK_THROWS_WITH(parse_results("a,b\n1,2\n", "e.csv"),
                      "e.csv:1: missing column 'suite' (not a hocbs bench results file?)");
    const std::string head = csv_header() + "\n";
    CHECK_THROWS_WITH(parse_results(head + "x,y\n", "e.csv"),
                      Catch::StartsWith("e.csv:2: expected "));
    std::string bad = csv_row(sample());
    bad.replace(bad.find(",30,"), 4, ",3x,");
    CHECK_THROWS_WITH(parse_results(head + bad + "\n", "e.csv"),
                      "e.csv:2: column k: not a number: '3x'");
    CHECK_THROWS_WITH(parse_results(head + "\"open\n", "e.csv"),
                      "e.csv:2: unterminated quoted field");
}

TEST_CASE("results: merge keeps one row per run, the later winning, in a stable order",
          "[bench][csv]") {
    RunRecord a = sample();
    RunRecord b = sample();
    b.k = 40;
    RunRecord a2 = sample();
    a2.status = "timeout";
    a2.valid = "";
    RunRecord c = sample();
    c.scen = "movingai/scen-cbs2018/lak503dmap-30agents-10.scen";
    RunRecord d = sample();
    d.scen = "movingai/scen-cbs2018/lak503dmap-30agents-2.scen";
    const auto merged = merge_results({{b, a, c}, {a2, d}});
    REQUIRE(merged.size() == 4);
    CHECK(merged[0].key() == a.key());
    CHECK(merged[0].status == "timeout");
    CHECK(merged[1].scen == d.scen);  // natural order: -2 before -10
    CHECK(merged[2].scen == c.scen);
    CHECK(merged[3].k == 40);
}

TEST_CASE("run_jobs: several processes, every solved plan validated", "[bench][runner]") {
    std::vector<Job> jobs;
    for (const char* name : {"corridor-pocket", "swap-2x3", "goal-pass"}) {
        for (const std::string& v : {std::string("CBS"), default_variant()}) {
            Job j;
            j.suite = "unit";
            j.map_name = name;
            j.scen = std::string(name) + ".scen";
            j.instance = name;
            j.map_path = std::string(HOCBS_SOURCE_DIR) + "/instances/" + name + ".map";
            j.scen_path = std::string(HOCBS_SOURCE_DIR) + "/instances/" + name + ".scen";
            j.k = 2;
            j.solver = v;
            j.time_limit_s = 30;
            jobs.push_back(j);
        }
    }
    Job broken = jobs[0];
    broken.map_path = "/nonexistent.map";
    broken.map_name = "broken";
    jobs.push_back(broken);
    std::vector<RunRecord> records;
    std::size_t last_done = 0;
    RunOptions opts;
    opts.parallel = 2;
    opts.on_record = [&](const RunRecord& r) { records.push_back(r); };
    opts.on_progress = [&](const Progress& p) { last_done = p.done; };
    run_jobs(jobs, opts);
    REQUIRE(records.size() == jobs.size());
    CHECK(last_done == jobs.size());
    for (const RunRecord& r : records) {
        INFO(r.key() << " " << r.status << " " << r.reason);
        if (r.map == "broken") {
            CHECK(r.status == "error");
            CHECK_THAT(r.reason, Catch::Contains("/nonexistent.map"));
        } else {
            CHECK(r.status == "optimal");
            CHECK(r.valid == "1");
            CHECK(r.peak_memory_bytes > 0);
        }
    }
}

TEST_CASE("job lists quote their words for the shell", "[bench][distribute]") {
    CHECK(process::shell_quote("plain/path-1.map") == "plain/path-1.map");
    CHECK(process::shell_quote("it's here") == "'it'\\''s here'");
    CHECK(process::shell_quote("") == "''");
    Job j;
    j.suite = "s";
    j.map_name = "m";
    j.scen = "a b.scen";
    j.instance = "a b";
    j.map_path = "/x/m.map";
    j.scen_path = "/x/a b.scen";
    j.k = 3;
    j.solver = "WDG+h";
    j.time_limit_s = 10;
    CHECK(
        job_command(j, "/bin/hocbs", "/parts", 7) ==
        "/bin/hocbs bench run-one --suite s --map-name m --scen-name 'a b.scen' --instance 'a b' "
        "--map /x/m.map "
        "--scen '/x/a b.scen' -k 3 --solver WDG+h --time-limit 10 --memory-limit 8192 --seed 0 -o "
        "/parts/000007.csv");
    SlurmOptions so;
    so.jobs_file = "/j.txt";
    so.parts_dir = "/parts";
    so.num_jobs = 2500;
    so.time_limit_s = 10;
    const std::string script = slurm_script(so);
    CHECK_THAT(script, Catch::Contains("#SBATCH --array=0-833") && Catch::Contains("CHUNK=3"));
}
