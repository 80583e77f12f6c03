// Fuzz harness: the validator's plan checker (mapfv::check_plan) on arbitrary plans
// for a fixed 5x4 instance with 4 agents, against a deliberately naive reference
// written here from docs/formats.md (pairwise, time step by time step, no cleverness).
// Input: a mode byte (movement rules, claimed SOC/makespan, number of paths), then
// per path a length and moves (wait, l, r, u, d, towards the goal, or any cell).
// Properties: the verdicts agree; the first violation has the reference's first kind
// and time (count, then start, then goal, then the earliest step in the order bounds,
// obstacle, jump, vertex, edge, following, rotation, then cost); at that step both
// report the same kinds; costs, SOC and makespan agree; truncation to one violation
// keeps the first one.
#include <algorithm>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>

#include <mapfv/check.hpp>
#include <mapfv/grid.hpp>

#include "fuzz_support.hpp"

namespace {

using mapfv::Cell;
using mapfv::Path;
using mapfv::ViolationKind;

const mapfv::Instance& fixed_instance() {
    static const mapfv::Instance inst = [] {
        mapfv::Instance i;
        i.grid = mapfv::Grid::from_rows({".....", ".@.@.", ".....", "..@.."});
        i.starts = {{0, 0}, {4, 0}, {0, 3}, {4, 3}};
        i.goals = {{4, 2}, {0, 2}, {2, 0}, {1, 3}};
        return i;
    }();
    return inst;
}

struct Reference {
    bool valid = true;
    std::optional<ViolationKind> first;
    std::optional<std::size_t> first_time;
    std::set<ViolationKind> kinds_at_first_step;  // the step kinds at the earliest bad step
    std::optional<std::size_t> first_step;
    std::vector<std::int64_t> costs;
    std::optional<std::int64_t> soc, makespan;
};

Cell at(const Path& p, std::size_t t) { return t < p.size() ? p[t] : p.back(); }

Reference reference_check(const mapfv::Instance& inst, const mapfv::Plan& plan,
                          const mapfv::CheckOptions& o) {
    Reference r;
    const mapfv::Grid& g = inst.grid;
    const auto& P = plan.paths;
    const std::size_t k = inst.starts.size();
    auto note = [&](ViolationKind kind, std::optional<std::size_t> t) {
        if (r.valid) {
            r.valid = false;
            r.first = kind;
            r.first_time = t;
        }
    };
    if (P.size() != k) {
        note(ViolationKind::count, std::nullopt);
        return r;
    }
    for (std::size_t i = 0; i < k; ++i) {
        if (P[i].empty())
            note(ViolationKind::start, std::nullopt);
        else if (P[i][0] != inst.starts[i])
            note(ViolationKind::start, 0);
    }
    for (std::size_t i = 0; i < k; ++i)
        if (!P[i].empty() && P[i].back() != inst.goals[i])
            note(ViolationKind::goal, P[i].size() - 1);
    // Costs: the first time after which the path stays at its goal.
    bool all = true;
    std::int64_t soc = 0, makespan = 0;
    for (std::size_t i = 0; i < k; ++i) {
        std::int64_t c = -1;
        if (!P[i].empty() && P[i].back() == inst.goals[i]) {
            c = static_cast<std::int64_t>(P[i].size()) - 1;
            while (c > 0 && P[i][static_cast<std::size_t>(c) - 1] == inst.goals[i]) --c;
        }
        r.costs.push_back(c);
        if (c < 0)
            all = false;
        else {
            soc += c;
            makespan = std::max(makespan, c);
        }
    }
    if (all) {
        r.soc = soc;
        r.makespan = makespan;
    }
    std::size_t horizon = 0;
    for (const Path& p : P) horizon = std::max(horizon, p.size());
    const bool watch = !o.allow_following || !o.allow_rotations;
    for (std::size_t t = 0; t < horizon && !r.first_step; ++t) {
        std::set<ViolationKind> kinds;
        auto active = [&](std::size_t i) { return P[i].size() > t; };
        for (std::size_t i = 0; i < k; ++i) {
            if (!active(i)) continue;
            const Cell c = P[i][t];
            if (!g.in_bounds(c))
                kinds.insert(ViolationKind::bounds);
            else if (g.blocked(c))
                kinds.insert(ViolationKind::obstacle);
            if (t > 0 && std::llabs(static_cast<long long>(c.x) - P[i][t - 1].x) +
                                 std::llabs(static_cast<long long>(c.y) - P[i][t - 1].y) >
                             1)
                kinds.insert(ViolationKind::jump);
        }
        for (std::size_t i = 0; i < k; ++i)
            for (std::size_t j = i + 1; j < k; ++j) {
                if (P[i].empty() || P[j].empty() || (!active(i) && !active(j))) continue;
                if (at(P[i], t) == at(P[j], t) && g.in_bounds(at(P[i], t)))
                    kinds.insert(ViolationKind::vertex);
            }
        if (t > 0) {
            // i moves u -> v (both on the map); j was at v at t-1.
            std::map<std::size_t, std::size_t> leader;
            for (std::size_t i = 0; i < k; ++i) {
                if (!active(i)) continue;
                const Cell u = P[i][t - 1], v = P[i][t];
                if (u == v || !g.in_bounds(u) || !g.in_bounds(v)) continue;
                for (std::size_t j = 0; j < k; ++j) {
                    if (j == i || !active(j) || P[j][t - 1] != v) continue;
                    if (P[j][t] == u)
                        kinds.insert(ViolationKind::edge);
                    else if (P[j][t] != v)
                        leader[i] = j;
                }
            }
            if (watch && !leader.empty()) {
                // Cycles of the "follows" relation are rotations (3+ agents).
                std::set<std::size_t> in_cycle;
                for (const auto& [start, unused] : leader) {
                    std::vector<std::size_t> walk{start};
                    std::size_t x = start;
                    while (leader.count(x)) {
                        x = leader.at(x);
                        const auto it = std::find(walk.begin(), walk.end(), x);
                        if (it != walk.end()) {
                            in_cycle.insert(it, walk.end());
                            break;
                        }
                        walk.push_back(x);
                    }
                }
                if (!in_cycle.empty()) kinds.insert(ViolationKind::rotation);
                if (!o.allow_following)
                    for (const auto& [i, unused] : leader)
                        if (!in_cycle.count(i)) kinds.insert(ViolationKind::following);
            }
        }
        if (!kinds.empty()) {
            r.first_step = t;
            r.kinds_at_first_step = kinds;
            note(*kinds.begin(), t);
        }
    }
    if (r.valid && r.soc) {
        auto claim = [&](std::optional<std::int64_t> c, std::int64_t actual) {
            if (c && *c != actual) note(ViolationKind::cost, std::nullopt);
        };
        claim(o.claimed_soc, *r.soc);
        claim(o.claimed_makespan, *r.makespan);
        if (o.check_plan_claims) {
            claim(plan.soc, *r.soc);
            claim(plan.makespan, *r.makespan);
        }
    }
    return r;
}

std::string show(const mapfv::Plan& plan, const mapfv::Report& report) {
    std::string s = "plan:\n";
    for (const Path& p : plan.paths) {
        for (Cell c : p) s += mapfv::to_string(c);
        s += "\n";
    }
    s += "report:\n";
    for (const auto& v : report.violations) s += "  " + v.message + "\n";
    return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    hocbs::fuzz::Bytes bytes(data, size);
    const mapfv::Instance& inst = fixed_instance();
    const std::uint8_t mode = bytes.byte();
    mapfv::CheckOptions options;
    options.allow_following = (mode & 1) == 0;
    options.allow_rotations = (mode & 2) == 0;
    if (mode & 4) options.claimed_soc = bytes.in_range(0, 40);
    if (mode & 8) options.claimed_makespan = bytes.in_range(0, 12);
    options.check_plan_claims = (mode & 0x40) == 0;
    const int delta = (mode >> 4) & 3;
    const std::size_t n = inst.starts.size() + (delta == 1 ? -1 : delta == 2 ? 1 : 0);

    mapfv::Plan plan;
    plan.format = mapfv::PlanFormat::json;
    if (mode & 0x80) plan.soc = bytes.in_range(0, 40);
    const mapfv::Grid& g = inst.grid;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t a = std::min(i, inst.starts.size() - 1);
        const int len = bytes.in_range(0, 11);
        Path p;
        for (int t = 0; t < len; ++t) {
            Cell c = p.empty() ? inst.starts[a] : p.back();
            const int op = bytes.byte() % 8;
            switch (op) {
                case 0:
                    break;
                case 1:
                    --c.x;
                    break;
                case 2:
                    ++c.x;
                    break;
                case 3:
                    --c.y;
                    break;
                case 4:
                    ++c.y;
                    break;
                case 5: {  // one step towards the goal, x first
                    const Cell goal = inst.goals[a];
                    if (c.x != goal.x)
                        c.x += goal.x > c.x ? 1 : -1;
                    else if (c.y != goal.y)
                        c.y += goal.y > c.y ? 1 : -1;
                    break;
                }
                case 6: {  // anywhere, also just off the map
                    c = {bytes.in_range(-1, g.width()), bytes.in_range(-1, g.height())};
                    break;
                }
                default:
                    c = inst.goals[a];
                    break;
            }
            p.push_back(c);
        }
        plan.paths.push_back(std::move(p));
    }

    const Reference ref = reference_check(inst, plan, options);
    options.max_violations = 0;
    const mapfv::Report all = mapfv::check_plan(inst, plan, options);
    const std::string ctx = show(plan, all);
    FUZZ_CHECK(all.valid() == ref.valid, "verdicts differ (reference says " +
                                             std::string(ref.valid ? "valid" : "invalid") + ")\n" +
                                             ctx);
    FUZZ_CHECK(!all.truncated, "truncated with max_violations = 0\n" + ctx);
    if (!ref.valid) {
        const mapfv::Violation& v = all.violations.front();
        FUZZ_CHECK(v.kind == *ref.first,
                   "first violation is " + std::string(mapfv::to_string(v.kind)) + ", reference " +
                       std::string(mapfv::to_string(*ref.first)) + "\n" + ctx);
        if (ref.first_time && (v.kind != ViolationKind::start && v.kind != ViolationKind::goal))
            FUZZ_CHECK(v.time == ref.first_time, "first violation at another time\n" + ctx);
        for (std::size_t i = 1; i < all.violations.size(); ++i) {
            const auto& a = all.violations[i - 1];
            const auto& b = all.violations[i];
            const bool step_a =
                a.kind >= ViolationKind::bounds && a.kind <= ViolationKind::rotation;
            const bool step_b =
                b.kind >= ViolationKind::bounds && b.kind <= ViolationKind::rotation;
            if (step_a && step_b)
                FUZZ_CHECK(*a.time < *b.time || (*a.time == *b.time && a.kind <= b.kind),
                           "step violations out of order\n" + ctx);
        }
        if (ref.first_step) {
            std::set<ViolationKind> kinds;
            for (const auto& x : all.violations)
                if (x.time == ref.first_step && x.kind >= ViolationKind::bounds &&
                    x.kind <= ViolationKind::rotation)
                    kinds.insert(x.kind);
            std::string want, got;
            for (auto k : ref.kinds_at_first_step) want += std::string(mapfv::to_string(k)) + " ";
            for (auto k : kinds) got += std::string(mapfv::to_string(k)) + " ";
            FUZZ_CHECK(kinds == ref.kinds_at_first_step,
                       "at t=" + std::to_string(*ref.first_step) + " the checker reports {" + got +
                           "}, the reference {" + want + "}\n" + ctx);
        }
    }
    if (plan.paths.size() == inst.starts.size()) {
        FUZZ_CHECK(all.costs == ref.costs, "per-agent costs differ\n" + ctx);
        FUZZ_CHECK(all.soc == ref.soc && all.makespan == ref.makespan,
                   "soc/makespan differ\n" + ctx);
    }
    for (const auto& v : all.violations) {
        FUZZ_CHECK(!v.message.empty(), "a violation without a message");
        FUZZ_CHECK(std::is_sorted(v.agents.begin(), v.agents.end()), "agents not ascending");
    }

    options.max_violations = 1;
    const mapfv::Report first = mapfv::check_plan(inst, plan, options);
    FUZZ_CHECK(first.valid() == all.valid(), "max_violations changes the verdict");
    if (!all.valid()) {
        FUZZ_CHECK(first.violations.size() == 1, "max_violations = 1 reports more than one");
        FUZZ_CHECK(first.violations[0].message == all.violations[0].message,
                   "truncation changes the first violation");
        // Found by this harness: a report cut at the limit after a start/goal
        // violation, or after the only one of the last time step, was not marked
        // truncated (fixed in validator/src/check.cpp; regression: truncated-flag).
        FUZZ_CHECK(
            all.violations.size() == 1 || first.truncated,
            "more violations exist but the one-violation report is not marked truncated\n" + ctx);
    }
    return 0;
}
