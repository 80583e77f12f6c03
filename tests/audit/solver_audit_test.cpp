// The solver audit as a C++ API (what a user's Catch2 test calls): the seeded tiny
// generators, shrinking, the verdicts of check_answer, audit_solver on correct and
// deliberately broken in-process solvers (each caught with the right verdict and a
// small counterexample), command_solver on tiny shell commands, crosscheck of the
// unsafe variants and the optimality-claim audit.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "audit/answer_check.hpp"
#include "audit/campaign.hpp"
#include "audit/claim.hpp"
#include "audit/command_solver.hpp"
#include "audit/shrink.hpp"
#include "audit/solver_audit.hpp"
#include "audit/tiny_generators.hpp"
#include "audit/validation.hpp"
#include "io/movingai.hpp"

using namespace hocbs;
using namespace hocbs::audit;
namespace fs = std::filesystem;

namespace {

Instance parse_instance(const std::string& rows_text, std::vector<Point> starts,
                        std::vector<Point> goals) {
    std::string map = "type octile\nheight ", row;
    std::vector<std::string> rows;
    std::istringstream in(rows_text);
    while (in >> row) rows.push_back(row);
    map += std::to_string(rows.size()) + "\nwidth " + std::to_string(rows[0].size()) + "\nmap\n";
    for (const std::string& r : rows) map += r + "\n";
    Instance inst;
    inst.grid = parse_map(map, "test.map");
    for (Point p : starts) inst.starts.push_back(inst.grid.cell(p));
    for (Point p : goals) inst.goals.push_back(inst.grid.cell(p));
    return inst;
}

// ICBS with a small node limit: CBS cannot prove infeasibility, so on the infeasible
// instances it runs to the limit, and ICBS nodes are cheap.
Solver hocbs_solver(const std::string& variant = "ICBS") {
    Limits limits;
    limits.node_limit = 1000;
    return variant_solver(*config_from_name(variant), limits);
}

// Each agent's shortest path, ignoring the others.
Solver ignores_conflicts() {
    return plan_solver([](const Instance& inst) -> std::optional<Plan> {
        Plan plan;
        for (int i = 0; i < inst.num_agents(); ++i) {
            Instance one;
            one.grid = inst.grid;
            one.starts = {inst.starts[i]};
            one.goals = {inst.goals[i]};
            const Result r = solve(one, *config_from_name("CBS"), {});
            if (r.status != SolveStatus::kOptimal) return std::nullopt;
            plan.push_back(r.plan[0]);
        }
        return plan;
    });
}

AuditOptions small_campaign(std::size_t count, std::uint64_t seed = 1) {
    AuditOptions o;
    o.count = count;
    o.seed = seed;
    o.shrink_options.max_attempts = 400;
    return o;
}

}  // namespace

TEST_CASE("audit generators: seeded, deterministic, well-formed and within the limits") {
    for (std::size_t i = 0; i < 200; ++i) {
        const TinyCase a = tiny_case(7, i), b = tiny_case(7, i);
        REQUIRE(a.instance.grid == b.instance.grid);
        REQUIRE(a.instance.starts == b.instance.starts);
        REQUIRE(a.instance.goals == b.instance.goals);
        const Instance& inst = a.instance;
        INFO("case " << i << " (" << to_string(a.kind) << ")\n"
                     << map_text(inst) << scen_text(inst, "x.map"));
        CHECK(inst.structural_problem() == "");
        CHECK(inst.num_agents() >= 1);
        CHECK(inst.num_agents() <= 5);
        CHECK(inst.grid.num_cells() >= 2);
        if (a.kind == TinyKind::kCorridor) {
            CHECK(inst.grid.height() == 3);
            CHECK(inst.grid.width() <= 7);
        } else {
            CHECK(inst.grid.width() <= 6);
            CHECK(inst.grid.height() <= 6);
        }
        if (a.kind == TinyKind::kInfeasible)
            CHECK(run_oracle(inst).status == mapfv::OracleStatus::infeasible);
    }
    // All three kinds occur, and the seed matters.
    std::set<TinyKind> kinds;
    for (std::size_t i = 0; i < 60; ++i) kinds.insert(tiny_case(1, i).kind);
    CHECK(kinds.size() == 3);
    CHECK_FALSE(tiny_case(1, 0).instance.grid == tiny_case(2, 0).instance.grid);
    // Limits are respected.
    TinyLimits small{3, 1, 2, 3};
    for (std::size_t i = 0; i < 100; ++i) {
        const Instance inst = tiny_case(3, i, small).instance;
        CHECK(inst.grid.width() <= 3);
        CHECK(inst.grid.height() == 1);
        CHECK(inst.num_agents() <= 2);
    }
}

TEST_CASE("audit shrinking: candidates are smaller and well-formed; shrink keeps a failing one") {
    const Instance inst =
        parse_instance("....\n.@..\n....", {{0, 0}, {3, 0}, {0, 2}}, {{3, 2}, {0, 0}, {2, 0}});
    const InstanceSize size = size_of(inst);
    const std::vector<Instance> candidates = shrink_candidates(inst);
    CHECK(candidates.size() > 10);
    for (const Instance& c : candidates) {
        CHECK(c.structural_problem() == "");
        CHECK(size_of(c) < size);
    }
    // "Fails" while two agents still cannot be at their goals at once with fewer than 2 free cells
    // ... Here: fails while there are at least two agents: the minimum is 2 agents on 2 cells.
    const ShrinkResult r = shrink(inst, [](const Instance& c) { return c.num_agents() >= 2; });
    CHECK(r.instance.num_agents() == 2);
    CHECK(r.instance.grid.num_free() <= 4);
    CHECK(r.instance.grid.num_cells() <= 4);
    CHECK(r.steps > 0);
    CHECK_FALSE(r.budget_exhausted);
}

TEST_CASE("audit expectations parse") {
    CHECK(parse_expectation("optimal")->kind == Expectation::Kind::kOptimal);
    CHECK(parse_expectation("feasible")->kind == Expectation::Kind::kFeasible);
    CHECK(parse_expectation("bounded:1.5")->bound == 1.5);
    CHECK_FALSE(parse_expectation("bounded:0.9"));
    CHECK_FALSE(parse_expectation("bounded:"));
    CHECK_FALSE(parse_expectation("bounded:2x"));
    CHECK_FALSE(parse_expectation("best"));
    CHECK(to_string(*parse_expectation("bounded:2")) == "bounded:2");
}

TEST_CASE("audit verdicts: each kind of bad answer is named") {
    const Instance inst =
        parse_instance("...\n@.@", {{0, 0}, {2, 0}}, {{2, 0}, {0, 0}});  // optimum 7
    const mapfv::OracleResult oracle = run_oracle(inst);
    REQUIRE(oracle.soc == 7);
    const Expectation optimal;
    auto verdict = [&](Answer a, Expectation e = {}) {
        return check_answer(inst, std::move(a), oracle, e).verdict;
    };
    Answer good;
    good.kind = Answer::Kind::kPlan;
    good.plan = oracle.plan;
    CHECK(verdict(good) == Verdict::kPassed);
    Answer slow = good;  // both agents wait first: valid, SOC 9
    for (auto& p : slow.plan.paths) p.insert(p.begin(), p.front());
    slow.plan.soc.reset();
    slow.plan.makespan.reset();
    CHECK(verdict(slow) == Verdict::kSuboptimal);
    CHECK(verdict(slow, *parse_expectation("bounded:1.3")) == Verdict::kPassed);
    CHECK(verdict(slow, *parse_expectation("bounded:1.2")) == Verdict::kSuboptimal);
    CHECK(verdict(slow, *parse_expectation("feasible")) == Verdict::kPassed);
    Answer swap;  // straight through each other
    swap.kind = Answer::Kind::kPlan;
    swap.plan.paths = {{{0, 0}, {1, 0}, {2, 0}}, {{2, 0}, {1, 0}, {0, 0}}};
    CHECK(verdict(swap) == Verdict::kInvalid);
    Answer none;
    CHECK(verdict(none) == Verdict::kNoPlan);
    Answer crash;
    crash.kind = Answer::Kind::kCrash;
    CHECK(verdict(crash) == Verdict::kCrash);
    Answer garbage;
    garbage.kind = Answer::Kind::kUnreadable;
    CHECK(verdict(garbage) == Verdict::kUnreadable);
    Answer limit;
    limit.kind = Answer::Kind::kLimit;
    CHECK(verdict(limit) == Verdict::kTimeout);
    Expectation complete;
    complete.complete = true;
    CHECK(verdict(limit, complete) == Verdict::kIncomplete);
    limit.lower_bound = 8;
    CHECK(verdict(limit) == Verdict::kUnsoundBound);
    // On an instance without solution, no plan passes and any plan fails.
    const Instance stuck = parse_instance("...", {{0, 0}, {2, 0}}, {{2, 0}, {0, 0}});
    const mapfv::OracleResult no = run_oracle(stuck);
    REQUIRE(no.status == mapfv::OracleStatus::infeasible);
    CHECK(check_answer(stuck, none, no, optimal).verdict == Verdict::kPassed);
    CHECK(check_answer(stuck, swap, no, optimal).verdict == Verdict::kPlanForInfeasible);
    // A limit on an instance without solution decided nothing: a timeout, not a pass.
    limit.lower_bound.reset();
    CHECK(check_answer(stuck, limit, no, optimal).verdict == Verdict::kTimeout);
}

TEST_CASE("audit_solver passes hocbs's own solver") {
    const AuditReport r = audit_solver(hocbs_solver(), small_campaign(60));
    INFO(r.describe());
    CHECK(r.ok());
    CHECK(r.tried == 60);
    CHECK(r.passed + r.timeouts + r.skipped == 60);
    CHECK(r.passed >= 45);
}

TEST_CASE("audit_solver catches a solver that ignores conflicts and shrinks it small") {
    const AuditReport r = audit_solver(ignores_conflicts(), small_campaign(100));
    INFO(r.describe());
    REQUIRE(!r.counterexamples.empty());
    const Verdict v = r.counterexamples.front().check.verdict;
    CHECK((v == Verdict::kInvalid || v == Verdict::kPlanForInfeasible));
    CHECK(r.counterexamples.front().instance.num_agents() <= 3);
    CHECK(r.counterexamples.front().instance.grid.num_free() <= 12);
}

TEST_CASE("audit_solver catches a suboptimal solver, unless only feasibility is expected") {
    const Solver base = hocbs_solver();
    const Solver delayed = [base](const Instance& inst) {
        Answer a = base(inst);
        if (a.kind != Answer::Kind::kPlan) return a;
        for (auto& p : a.plan.paths) p.insert(p.begin(), p.front());
        a.plan.soc.reset();
        a.plan.makespan.reset();
        return a;
    };
    const AuditReport r = audit_solver(delayed, small_campaign(50));
    INFO(r.describe());
    REQUIRE(!r.counterexamples.empty());
    CHECK(r.counterexamples.front().check.verdict == Verdict::kSuboptimal);
    CHECK(r.counterexamples.front().instance.num_agents() == 1);
    CHECK(r.counterexamples.front().instance.grid.num_free() <= 2);
    AuditOptions feasible = small_campaign(30);
    feasible.expectation = *parse_expectation("feasible");
    CHECK(audit_solver(delayed, feasible).ok());
}

TEST_CASE(
    "audit_solver reports a solver that throws as a crash, and one that forgets goals as invalid") {
    const Solver base = hocbs_solver();
    const Solver crashes = [base](const Instance& inst) {
        if (inst.grid.height() == 1) throw std::runtime_error("1-row map");
        return base(inst);
    };
    const AuditReport crash = audit_solver(crashes, small_campaign(200));
    INFO(crash.describe());
    REQUIRE(!crash.counterexamples.empty());
    CHECK(crash.counterexamples.front().check.verdict == Verdict::kCrash);
    CHECK(crash.counterexamples.front().instance.grid.height() == 1);
    CHECK(crash.counterexamples.front().instance.grid.num_cells() == 2);
    // Forgets agents already at their goals: drops them from the plan.
    const Solver forgets = [base](const Instance& inst) {
        Answer a = base(inst);
        if (a.kind != Answer::Kind::kPlan) return a;
        std::vector<mapfv::Path> kept;
        for (std::size_t i = 0; i < a.plan.paths.size(); ++i)
            if (a.plan.paths[i].size() > 1) kept.push_back(a.plan.paths[i]);
        a.plan.paths = kept;
        return a;
    };
    const AuditReport r = audit_solver(forgets, small_campaign(200));
    INFO(r.describe());
    REQUIRE(!r.counterexamples.empty());
    CHECK(r.counterexamples.front().check.verdict == Verdict::kInvalid);
    CHECK(r.counterexamples.front().instance.num_agents() <= 2);
}

TEST_CASE("crosscheck: the unsafe split without additional nodes loses the optimum") {
    AuditOptions o = small_campaign(300, 1);
    Limits limits;
    limits.node_limit = 1000;
    const AuditReport r =
        audit_solvers(variant_solvers({"ICBS+h!unsafe:no-additional-nodes"}, limits), o);
    INFO(r.describe());
    REQUIRE(!r.counterexamples.empty());
    CHECK(r.counterexamples.front().check.verdict == Verdict::kSuboptimal);
    CHECK(r.counterexamples.front().instance.num_agents() == 2);
    // The safe variants agree with the oracle on the same instances.
    o.count = 25;
    limits.node_limit = 200;
    CHECK(audit_solvers(variant_solvers({"ICBS", "ICBS+h"}, limits), o).ok());
}

TEST_CASE("command_solver: crash, garbage, timeout and no plan from shell commands") {
    const fs::path work =
        fs::temp_directory_path() / ("hocbs-audit-test-" + std::to_string(::getpid()));
    fs::create_directories(work);
    const Instance inst = parse_instance("...\n@.@", {{0, 0}, {2, 0}}, {{2, 0}, {0, 0}});
    auto run = [&](const std::string& cmd, double timeout = 5) {
        CommandOptions o;
        o.command_template = cmd;
        o.work_dir = work;
        o.timeout_s = timeout;
        return command_solver(o)(inst);
    };
    CHECK(run("kill -SEGV $$ # {map} {scen} {out}").kind == Answer::Kind::kCrash);
    CHECK(run("echo 'hello {k}' > {out} # {map} {scen}").kind == Answer::Kind::kUnreadable);
    CHECK(run("sleep 3 # {map} {scen} {out}", 0.2).kind == Answer::Kind::kLimit);
    CHECK(run("exit 1 # {map} {scen} {out}").kind == Answer::Kind::kNoPlan);
    const Answer ok =
        run("printf 'Agent 0: (0,0)->(0,1)->(1,1)->(0,1)->(0,2)->\\nAgent 1: "
            "(0,2)->(0,2)->(0,1)->(0,0)->\\n' > {out} # {map} {scen}");
    REQUIRE(ok.kind == Answer::Kind::kPlan);
    CHECK(check_answer(inst, ok, run_oracle(inst), {}).verdict == Verdict::kPassed);
    CHECK_THROWS_AS(run("solver {map} {scen}"), std::invalid_argument);
    // {time} is exact; {time_ceil} and {time_ms} for programs that want integers.
    CHECK(expand_command("x {map} {k} {time} ${HOME}", "a b.map", "s", 3, "o", 2.5) ==
          "x 'a b.map' 3 2.5 ${HOME}");
    CHECK(expand_command("{time} {time_ceil} {time_ms} {{x}}", "m", "s", 1, "o", 0.2) ==
          "0.2 1 200 {x}");
    CHECK(expand_command("{time} {time_ceil}", "m", "s", 1, "o", 10) == "10 10");
    CHECK(expand_command("{time}", "m", "s", 1, "o", 1.5) == "1.5");
    // An unknown placeholder is refused, before any run.
    CHECK_THROWS_AS(run("solver {map} {scen} {out} -n {n}"), std::invalid_argument);
    CHECK_THROWS_AS(expand_command("a {map", "m", "s", 1, "o", 1), std::invalid_argument);
    // A solver that stops at its own limit without a plan is a timeout, not a failure:
    // it says so ("Timeout," in CBSH2-RTC's stats, "solved=0" in lacam's) or it used its time.
    CHECK(run("echo 'runtime,Timeout,0' # {map} {scen} {out}").kind == Answer::Kind::kLimit);
    CHECK(run("echo 'solved=0' >&2 # {map} {scen} {out}").kind == Answer::Kind::kLimit);
    CHECK(run("sleep 0.4 # {map} {scen} {out}", 0.4).kind == Answer::Kind::kLimit);
    // A crash keeps the solver's own stderr tail.
    const Answer crash =
        run("echo 'assertion failed: x < n' >&2; kill -ABRT $$ # {map} {scen} {out}");
    CHECK(crash.kind == Answer::Kind::kCrash);
    CHECK(crash.detail.find("assertion failed: x < n") != std::string::npos);
    CHECK(fs::is_empty(work));  // each run's files are removed
    fs::remove_all(work);
}

TEST_CASE("write_counterexample never overwrites") {
    const fs::path dir =
        fs::temp_directory_path() / ("hocbs-audit-keep-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const AuditReport r = audit_solver(ignores_conflicts(), small_campaign(100));
    REQUIRE(!r.counterexamples.empty());
    const auto a = write_counterexample(r.counterexamples.front(), dir, "cx");
    const auto b = write_counterexample(r.counterexamples.front(), dir, "cx");
    CHECK(a.front().filename() == "cx.map");
    CHECK(b.front().filename() == "cx-2.map");
    // The kept pair reads back as the shrunk instance.
    const Instance back = read_instance(a[0].string(), a[1].string(),
                                        r.counterexamples.front().instance.num_agents());
    CHECK(back.grid == r.counterexamples.front().instance.grid);
    CHECK(back.starts == r.counterexamples.front().instance.starts);
    fs::remove_all(dir);
}

TEST_CASE("audit_claim: confirmed, refuted with a cheaper witness, invalid") {
    const Instance inst = parse_instance("...\n@.@", {{0, 0}, {2, 0}}, {{2, 0}, {0, 0}});
    const mapfv::OracleResult oracle = run_oracle(inst);
    const ClaimResult ok = audit_claim(inst, oracle.plan);
    CHECK(ok.verdict == ClaimVerdict::kConfirmed);
    CHECK(ok.optimum == 7);
    mapfv::Plan slow = oracle.plan;
    for (auto& p : slow.paths) p.insert(p.begin(), p.front());
    slow.soc.reset();
    slow.makespan.reset();
    const ClaimResult refuted = audit_claim(inst, slow);
    CHECK(refuted.verdict == ClaimVerdict::kRefuted);
    REQUIRE(refuted.witness);
    const mapfv::Report w = mapfv::check_plan(to_mapfv(inst), *refuted.witness);
    CHECK(w.valid());
    CHECK(w.soc == 7);
    ClaimOptions wrong;
    wrong.claimed_soc = 6;
    CHECK(audit_claim(inst, oracle.plan, wrong).verdict == ClaimVerdict::kInvalid);
    ClaimOptions tight;  // no oracle, one CT node: the bound (6) does not settle it
    tight.use_oracle = false;
    tight.limits.node_limit = 0;
    tight.variant = "CBS";
    CHECK(audit_claim(inst, oracle.plan, tight).verdict == ClaimVerdict::kUndecided);
}

namespace {

// Crashes on instances of three or more agents, ignores conflicts on the others: two
// failure classes (crash, and invalid plans).
Solver two_kinds_of_wrong() {
    const Solver sloppy = ignores_conflicts();
    return [sloppy](const Instance& inst) -> Answer {
        if (inst.num_agents() >= 3) throw std::runtime_error("three is a crowd");
        return sloppy(inst);
    };
}

}  // namespace

TEST_CASE("audit campaigns: --keep-going collects one shrunk counterexample per failure class") {
    AuditOptions o = small_campaign(120, 3);
    const AuditReport first = audit_solver(two_kinds_of_wrong(), o);
    CHECK(first.stopped_at_failure);
    REQUIRE(first.counterexamples.size() == 1);
    o.keep_going = true;
    const AuditReport all = audit_solver(two_kinds_of_wrong(), o);
    INFO(all.describe());
    CHECK_FALSE(all.stopped_at_failure);
    CHECK(all.tried == 120);
    CHECK(all.cases.size() == 120);
    std::set<Verdict> classes;
    for (const Counterexample& c : all.counterexamples) classes.insert(c.check.verdict);
    CHECK(classes.count(Verdict::kCrash) == 1);
    CHECK(classes.count(Verdict::kInvalid) == 1);
    CHECK(all.counterexamples.size() == classes.size());  // one per class
    // Each is shrunk within its class: the crash to three agents, the invalid plan to two.
    for (const Counterexample& c : all.counterexamples) {
        if (c.check.verdict == Verdict::kCrash) CHECK(c.instance.num_agents() == 3);
        if (c.check.verdict == Verdict::kInvalid) CHECK(c.instance.num_agents() == 2);
    }
    // The per-class counts add up to the failures, and each case's outcome is kept.
    std::size_t sum = 0, occurrences = 0;
    for (const auto& [verdict, n] : all.failures_by_class) sum += n;
    for (const Counterexample& c : all.counterexamples) occurrences += c.occurrences;
    CHECK(sum == all.failures);
    CHECK(occurrences == all.failures);
    std::size_t failed_cases = 0;
    for (const CaseResult& c : all.cases) {
        CHECK(c.digest.size() == 16);
        failed_cases += is_failure(c.verdict) ? 1 : 0;
    }
    CHECK(failed_cases == all.failures);
    CHECK(all.describe().find("instances/s") != std::string::npos);
}

TEST_CASE("audit campaigns: --feasible-only skips the instances without solution") {
    // A solver that crashes on every instance without solution.
    const Solver picky = [](const Instance& inst) -> Answer {
        if (run_oracle(inst).status == mapfv::OracleStatus::infeasible)
            throw std::runtime_error("segfault");
        return hocbs_solver()(inst);
    };
    AuditOptions o = small_campaign(80, 5);
    o.shrink = false;
    const AuditReport plain = audit_solver(picky, o);
    REQUIRE(!plain.counterexamples.empty());
    CHECK(plain.counterexamples.front().check.verdict == Verdict::kCrash);
    o.feasible_only = true;
    const AuditReport feasible = audit_solver(picky, o);
    INFO(feasible.describe());
    CHECK(feasible.ok());
    CHECK(feasible.skipped_infeasible > 0);
    for (const CaseResult& c : feasible.cases)
        if (c.kind == TinyKind::kInfeasible) CHECK(c.verdict == Verdict::kSkipped);
}

TEST_CASE("audit campaigns: parallel runs give the same report as one") {
    for (const bool keep_going : {false, true}) {
        AuditOptions o = small_campaign(60, 11);
        o.keep_going = keep_going;
        o.shrink = false;
        const AuditReport one = audit_solver(two_kinds_of_wrong(), o);
        o.jobs = 3;
        const AuditReport three = audit_solver(two_kinds_of_wrong(), o);
        REQUIRE(one.cases.size() == three.cases.size());
        for (std::size_t i = 0; i < one.cases.size(); ++i) {
            CHECK(one.cases[i].index == three.cases[i].index);
            CHECK(one.cases[i].verdict == three.cases[i].verdict);
            CHECK(one.cases[i].digest == three.cases[i].digest);
        }
        CHECK(one.failures_by_class == three.failures_by_class);
        REQUIRE(one.counterexamples.size() == three.counterexamples.size());
        for (std::size_t i = 0; i < one.counterexamples.size(); ++i)
            CHECK(one.counterexamples[i].original.index == three.counterexamples[i].original.index);
    }
}

TEST_CASE("audit campaigns: --max-size bounds every generated map, corridors included") {
    for (const std::string size : {"6x6", "4x3", "3x5", "2x1", "6x2"}) {
        const std::optional<TinyLimits> limits = tiny_limits_for_size(size);
        REQUIRE(limits);
        for (std::size_t i = 0; i < 400; ++i) {
            const TinyCase c = tiny_case(1, i, *limits);
            INFO(size << " case " << i << " " << to_string(c.kind));
            CHECK(c.instance.grid.width() <= limits->max_width);
            CHECK(c.instance.grid.height() <= limits->max_height);
        }
    }
    for (const std::string bad :
         {"", "x", "7x6", "0x4", "1x1", "3x", "x3", "3x3x3", "-3x3", "3 x3", "+3x3"})
        CHECK_FALSE(tiny_limits_for_size(bad));
}

TEST_CASE("variant_solver: a time per agent scales the limit with the instance") {
    // Four agents crossing an open 60x60 map: its distance tables alone (BFS over 3,600
    // cells per agent, reading the clock) take far more than 4 microseconds.
    std::string open;
    for (int y = 0; y < 60; ++y) open += std::string(60, '.') + (y < 59 ? "\n" : "");
    const Instance inst = parse_instance(open, {{0, 0}, {59, 0}, {0, 59}, {59, 59}},
                                         {{59, 59}, {0, 59}, {59, 0}, {0, 0}});
    const SolverConfig config = *config_from_name("ICBS");
    CHECK(variant_solver(config, {}, 0)(inst).kind == Answer::Kind::kPlan);
    const Answer cut = variant_solver(config, {}, 1e-6)(inst);
    CHECK(cut.kind == Answer::Kind::kLimit);
    CHECK(cut.detail.find("timeout") != std::string::npos);
    // At most the run's own time limit: a generous time per agent does not lift it.
    Limits tight;
    tight.time_s = 1e-6;
    CHECK(variant_solver(config, tight, 100)(inst).kind == Answer::Kind::kLimit);
}
