// The plan checker. One pass over time with a per-cell occupancy array (stamped with
// the time step), plus a "parked" array for agents whose path has ended, so the cost
// is linear in the length of the paths; no pairwise comparison of agents.
#include "mapfv/check.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace mapfv {

std::string_view to_string(ViolationKind kind) {
    switch (kind) {
        case ViolationKind::count:
            return "count";
        case ViolationKind::start:
            return "start";
        case ViolationKind::goal:
            return "goal";
        case ViolationKind::bounds:
            return "bounds";
        case ViolationKind::obstacle:
            return "obstacle";
        case ViolationKind::jump:
            return "jump";
        case ViolationKind::vertex:
            return "vertex";
        case ViolationKind::edge:
            return "edge";
        case ViolationKind::following:
            return "following";
        case ViolationKind::rotation:
            return "rotation";
        case ViolationKind::cost:
            return "cost";
    }
    return "?";
}

std::string agent_list(const std::vector<std::size_t>& agents) {
    std::string s;
    for (std::size_t i = 0; i < agents.size(); ++i) {
        if (i > 0) s += i + 1 == agents.size() ? " and " : ", ";
        s += std::to_string(agents[i]);
    }
    return s;
}

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

std::string steps_text(std::size_t t) {
    return "from t=" + std::to_string(t - 1) + " to t=" + std::to_string(t);
}

std::string agent_word(std::size_t i) { return "agent " + std::to_string(i); }

class Checker {
  public:
    Checker(const Instance& instance, const Plan& plan, const CheckOptions& options, Report& report)
        : grid_(instance.grid),
          instance_(instance),
          plan_(plan),
          options_(options),
          report_(report),
          limit_(options.max_violations == 0 ? std::numeric_limits<std::size_t>::max()
                                             : options.max_violations) {}

    void run() {
        const std::size_t k = instance_.num_agents();
        report_.num_agents = k;
        // Up to each agent's final arrival at its last cell: the same for every format
        // of one motion (padded or trimmed paths).
        for (const Path& p : plan_.paths)
            if (!p.empty()) report_.steps += static_cast<std::uint64_t>(path_cost(p, p.back()));
        if (plan_.format == PlanFormat::cbsh) cbsh_convention_note();
        if (plan_.paths.size() != k) {
            const std::size_t n = plan_.paths.size();
            std::string m = "count: the plan has " + std::to_string(n) +
                            (n == 1 ? " path" : " paths") + " but the scenario has " +
                            std::to_string(k) + (k == 1 ? " agent" : " agents");
            if (n == 0 && plan_.status) m += " (the plan's status is \"" + *plan_.status + "\")";
            add({ViolationKind::count, {}, std::nullopt, {}, m});
            return;
        }
        check_ends();
        costs();
        // A full report skips the rest, which may hold more violations.
        if (!full())
            scan();
        else
            report_.truncated = true;
        if (!full())
            claims();
        else
            report_.truncated = true;
        if (!report_.valid()) tracker_convention_note();
    }

  private:
    const Grid& grid_;
    const Instance& instance_;
    const Plan& plan_;
    const CheckOptions& options_;
    Report& report_;
    const std::size_t limit_;
    bool goal_missed_ = false;

    bool full() const { return report_.violations.size() >= limit_; }
    void add(Violation v) {
        if (full()) {
            report_.truncated = true;
            return;
        }
        report_.violations.push_back(std::move(v));
    }

    // start and goal, per agent.
    void check_ends() {
        for (std::size_t i = 0; i < plan_.paths.size(); ++i) {
            const Path& p = plan_.paths[i];
            if (p.empty()) {
                add({ViolationKind::start,
                     {i},
                     std::nullopt,
                     {},
                     "start: " + agent_word(i) + " has an empty path"});
                goal_missed_ = true;
                continue;
            }
            if (p.front() != instance_.starts[i])
                add({ViolationKind::start,
                     {i},
                     0,
                     {p.front()},
                     "start: " + agent_word(i) + " starts at " + to_string(p.front()) +
                         " but its start is " + to_string(instance_.starts[i])});
        }
        for (std::size_t i = 0; i < plan_.paths.size(); ++i) {
            const Path& p = plan_.paths[i];
            if (!p.empty() && p.back() != instance_.goals[i]) {
                goal_missed_ = true;
                add({ViolationKind::goal,
                     {i},
                     p.size() - 1,
                     {p.back()},
                     "goal: " + agent_word(i) + " ends at " + to_string(p.back()) +
                         " but its goal is " + to_string(instance_.goals[i])});
            }
        }
    }

    // An invalid Tracker plan: would the other up/down convention reach the goals (say
    // so when goals are missed), or even give a valid plan (say so in any case)?
    void tracker_convention_note() {
        if (plan_.format != PlanFormat::tracker || plan_.tracker_actions.empty()) return;
        Plan other;
        other.format = PlanFormat::json;
        other.paths =
            decode_tracker_actions(plan_.tracker_actions, instance_.starts, !plan_.flip_up_down);
        for (std::size_t i = 0; i < other.paths.size(); ++i)
            if (other.paths[i].empty() || other.paths[i].back() != instance_.goals[i]) return;
        const std::string convention =
            plan_.flip_up_down
                ? "the documented up/down convention ('d' is y+1)"
                : "the other up/down convention ('u' is y+1, as in some Tracker code and exports)";
        const std::string rerun =
            plan_.flip_up_down ? "rerun without --flip-up-down" : "rerun with --flip-up-down";
        CheckOptions o = options_;
        o.max_violations = 1;
        o.check_plan_claims = false;
        const Report r = check_plan(instance_, other, o);
        std::string note;
        if (r.valid())
            note = std::string(goal_missed_ ? "goals are missed, but " : "") + "under " +
                   convention + " the plan is valid (soc " + std::to_string(r.soc.value_or(-1)) +
                   "): " + rerun;
        else if (goal_missed_)
            note = "every goal is reached under " + convention + " (" + rerun +
                   "), but then the first violation is: " + r.violations.front().message;
        else
            return;
        report_.notes.push_back(note);
    }

    // A CBSH2-RTC/EECBS plan judged with cells free that those solvers block (they
    // block every character but '.'): say how many, and how to judge it as they do.
    void cbsh_convention_note() {
        const std::vector<SymbolCount> differ = cells_blocked_differently(grid_, kCbshBlocked);
        if (differ.empty()) return;
        const std::size_t total = total_cells(differ);
        const std::string which = describe(differ);
        report_.notes.push_back(
            "CBSH2-RTC and EECBS (the cbsh format) block every map character but '.', but " +
            std::to_string(total) + (total == 1 ? " cell" : " cells") +
            " of this map are free under the blocked set " + grid_.blocked_set() + " (" + which +
            "): to judge the plan as they do, rerun with --blocked '" + std::string(kCbshBlocked) +
            "'");
    }

    struct Occupant {
        std::uint32_t stamp = 0;  // time + 1 of the last write; 0 = never
        std::uint32_t agent = 0;
    };

    void scan() {
        const std::size_t k = plan_.paths.size();
        std::vector<std::uint32_t> order;
        std::vector<std::size_t> len(k);
        std::size_t horizon = 0;
        for (std::size_t i = 0; i < k; ++i) {
            len[i] = plan_.paths[i].size();
            horizon = std::max(horizon, len[i]);
            if (len[i] > 0) order.push_back(static_cast<std::uint32_t>(i));
        }
        // Longest first: the agents still moving at time t are a prefix of `order`.
        std::stable_sort(order.begin(), order.end(),
                         [&](std::uint32_t a, std::uint32_t b) { return len[a] > len[b]; });
        std::vector<Occupant> occ(grid_.size());
        std::vector<std::uint32_t> parked(grid_.size(), kNone);
        const bool watch_following = !options_.allow_following || !options_.allow_rotations;
        std::vector<std::uint32_t> leader(watch_following ? k : 0);
        std::vector<std::size_t> leader_stamp(watch_following ? k : 0, 0);
        std::vector<std::size_t> visit_stamp(watch_following ? k : 0, 0);
        std::vector<std::size_t> walk_of(watch_following ? k : 0, 0);
        std::vector<std::size_t> cycle_stamp(watch_following ? k : 0, 0);
        std::vector<std::uint32_t> followers;
        std::vector<Violation> step;
        std::size_t active = order.size();
        const auto& paths = plan_.paths;
        auto pos = [&](std::size_t j, std::size_t t) {
            return t < len[j] ? paths[j][t] : paths[j][len[j] - 1];
        };

        for (std::size_t t = 0; t < horizon; ++t) {
            while (active > 0 && len[order[active - 1]] <= t) --active;
            step.clear();
            followers.clear();
            const auto stamp_prev = static_cast<std::uint32_t>(t);  // written at t - 1
            const auto stamp_now = static_cast<std::uint32_t>(t + 1);

            // Pass A: swaps and following, against the occupancy of time t - 1.
            if (t > 0) {
                for (std::size_t a = 0; a < active; ++a) {
                    const std::uint32_t i = order[a];
                    const Cell u = paths[i][t - 1], v = paths[i][t];
                    if (u == v || !grid_.in_bounds(u) || !grid_.in_bounds(v)) continue;
                    const Occupant e = occ[grid_.index(v)];
                    if (e.stamp != stamp_prev || e.agent == i) continue;
                    const std::uint32_t j = e.agent;
                    const Cell pj = pos(j, t);
                    if (pj == u) {
                        // j sees the same swap from its side only if i is the occupant
                        // recorded at u; report it once.
                        const Occupant eu = occ[grid_.index(u)];
                        const bool j_reports = eu.stamp == stamp_prev && eu.agent == i;
                        if (i < j || !j_reports) {
                            const std::size_t lo = std::min(i, j), hi = std::max(i, j);
                            const Cell lo_from = lo == i ? u : v, hi_from = lo == i ? v : u;
                            step.push_back({ViolationKind::edge,
                                            {lo, hi},
                                            t,
                                            {lo_from, hi_from},
                                            "edge conflict: agents " + std::to_string(lo) +
                                                " and " + std::to_string(hi) + " swap cells " +
                                                to_string(lo_from) + " and " + to_string(hi_from) +
                                                " " + steps_text(t)});
                        }
                    } else if (pj != v && watch_following) {
                        leader[i] = j;
                        leader_stamp[i] = t;
                        followers.push_back(i);
                    }
                }
            }
            if (!followers.empty())
                following_and_rotations(t, followers, leader, leader_stamp, visit_stamp, walk_of,
                                        cycle_stamp, step, pos);

            // Pass B: bounds, obstacles, jumps and vertex conflicts at time t.
            for (std::size_t a = 0; a < active; ++a) {
                const std::uint32_t i = order[a];
                const Cell c = paths[i][t];
                const bool inside = grid_.in_bounds(c);
                if (!inside)
                    step.push_back({ViolationKind::bounds,
                                    {i},
                                    t,
                                    {c},
                                    "bounds: " + agent_word(i) + " at " + to_string(c) +
                                        " at t=" + std::to_string(t) + " is outside the " +
                                        std::to_string(grid_.width()) + "x" +
                                        std::to_string(grid_.height()) + " map"});
                else if (grid_.blocked(c))
                    step.push_back({ViolationKind::obstacle,
                                    {i},
                                    t,
                                    {c},
                                    "obstacle: " + agent_word(i) + " at " + to_string(c) +
                                        " at t=" + std::to_string(t) + " is on a blocked cell '" +
                                        std::string(1, grid_.symbol(c)) + "'"});
                if (t > 0) {
                    const Cell p = paths[i][t - 1];
                    const long long d = std::llabs(static_cast<long long>(c.x) - p.x) +
                                        std::llabs(static_cast<long long>(c.y) - p.y);
                    if (d > 1)
                        step.push_back({ViolationKind::jump,
                                        {i},
                                        t,
                                        {p, c},
                                        "jump: " + agent_word(i) + " moves from " + to_string(p) +
                                            " to " + to_string(c) + " " + steps_text(t) +
                                            " (not a wait or a move to a 4-neighbour)"});
                }
                if (!inside) continue;
                const std::size_t cell = grid_.index(c);
                Occupant& e = occ[cell];
                if (e.stamp == stamp_now) {
                    step.push_back(vertex(e.agent, i, c, t));
                } else {
                    // An agent whose path has ended stays at its last cell.
                    const std::uint32_t j = parked[cell];
                    if (j != kNone && j != i) step.push_back(vertex(j, i, c, t));
                    e = {stamp_now, i};
                }
                if (t + 1 == len[i] && parked[cell] == kNone) parked[cell] = i;
            }

            if (!step.empty()) {
                std::stable_sort(step.begin(), step.end(),
                                 [](const Violation& x, const Violation& y) {
                                     if (x.kind != y.kind) return x.kind < y.kind;
                                     return x.agents < y.agents;
                                 });
                for (Violation& v : step) add(std::move(v));
                if (full()) {
                    if (t + 1 < horizon) report_.truncated = true;
                    return;
                }
            }
        }
    }

    Violation vertex(std::uint32_t j, std::uint32_t i, Cell c, std::size_t t) {
        const std::size_t lo = std::min(i, j), hi = std::max(i, j);
        std::string m = "vertex conflict: agents " + std::to_string(lo) + " and " +
                        std::to_string(hi) + " both at " + to_string(c) +
                        " at t=" + std::to_string(t);
        // Say so when one of them has finished: it is at its goal for good (a passer-by).
        for (const std::size_t a : {lo, hi}) {
            const std::int64_t cost = report_.costs[a];
            if (cost >= 0 && static_cast<std::int64_t>(t) >= cost)
                m += " (" + agent_word(a) +
                     " has finished and waits at its goal since t=" + std::to_string(cost) + ")";
        }
        return {ViolationKind::vertex, {lo, hi}, t, {c}, m};
    }

    // Followers of step t -> `following` (outside cycles) and `rotation` (cycles of
    // 3+ agents; 2-cycles are swaps and never recorded as following).
    template <class Pos>
    void following_and_rotations(std::size_t t, std::vector<std::uint32_t>& followers,
                                 const std::vector<std::uint32_t>& leader,
                                 const std::vector<std::size_t>& leader_stamp,
                                 std::vector<std::size_t>& visit_stamp,
                                 std::vector<std::size_t>& walk_of,
                                 std::vector<std::size_t>& cycle_stamp,
                                 std::vector<Violation>& step, const Pos& pos) {
        std::sort(followers.begin(), followers.end());
        std::vector<std::uint32_t> chain;
        for (const std::uint32_t f : followers) {
            if (visit_stamp[f] == t) continue;
            chain.clear();
            std::uint32_t x = f;
            while (true) {
                if (visit_stamp[x] == t) {
                    if (walk_of[x] == f) {  // a cycle: from x to the end of the chain
                        auto it = std::find(chain.begin(), chain.end(), x);
                        std::vector<std::uint32_t> cycle(it, chain.end());
                        for (std::uint32_t m : cycle) cycle_stamp[m] = t;
                        if (!options_.allow_rotations || !options_.allow_following)
                            step.push_back(rotation(cycle, t, pos));
                    }
                    break;
                }
                visit_stamp[x] = t;
                walk_of[x] = f;
                chain.push_back(x);
                if (leader_stamp[x] != t) break;
                x = leader[x];
            }
        }
        if (options_.allow_following) return;
        for (const std::uint32_t i : followers) {
            if (cycle_stamp[i] == t) continue;
            const std::uint32_t j = leader[i];
            const Cell v = pos(i, t);
            step.push_back({ViolationKind::following,
                            {std::min<std::size_t>(i, j), std::max<std::size_t>(i, j)},
                            t,
                            {v},
                            "following: " + agent_word(i) + " moves into " + to_string(v) + " as " +
                                agent_word(j) + " leaves it, " + steps_text(t)});
        }
    }

    template <class Pos>
    Violation rotation(std::vector<std::uint32_t> cycle, std::size_t t, const Pos& pos) {
        // cycle[n] moves into the cell that cycle[n + 1] leaves; start at the smallest.
        std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
        std::vector<std::size_t> agents(cycle.begin(), cycle.end());
        std::sort(agents.begin(), agents.end());
        std::vector<Cell> cells;
        std::string path;
        for (std::uint32_t m : cycle) {
            cells.push_back(pos(m, t - 1));
            path += to_string(pos(m, t - 1)) + " -> ";
        }
        path += to_string(pos(cycle.front(), t - 1));
        return {ViolationKind::rotation, agents, t, cells,
                "rotation: agents " + agent_list(agents) + " move along the cycle " + path + " " +
                    steps_text(t)};
    }

    void costs() {
        const std::size_t k = plan_.paths.size();
        report_.costs.assign(k, -1);
        std::int64_t soc = 0, makespan = 0;
        bool all = true;
        for (std::size_t i = 0; i < k; ++i) {
            const std::int64_t c = path_cost(plan_.paths[i], instance_.goals[i]);
            report_.costs[i] = c;
            if (c < 0) {
                all = false;
                continue;
            }
            soc += c;
            makespan = std::max(makespan, c);
        }
        if (all) {
            report_.soc = soc;
            report_.makespan = makespan;
        }
    }

    void claims() {
        if (!report_.soc) return;  // some agent misses its goal: already reported
        auto claim = [&](std::optional<std::int64_t> claimed, std::int64_t actual,
                         const std::string& what, const std::string& source) {
            if (claimed && *claimed != actual)
                add({ViolationKind::cost,
                     {},
                     std::nullopt,
                     {},
                     "cost: " + source + " " + what + " " + std::to_string(*claimed) +
                         " but the plan's " + what + " is " + std::to_string(actual)});
        };
        claim(options_.claimed_soc, *report_.soc, "soc", "claimed");
        claim(options_.claimed_makespan, *report_.makespan, "makespan", "claimed");
        if (options_.check_plan_claims) {
            claim(plan_.soc, *report_.soc, "soc", "the plan file says");
            claim(plan_.makespan, *report_.makespan, "makespan", "the plan file says");
        }
    }
};

}  // namespace

std::string_view verdict(const Report& report) {
    if (report.valid()) return "valid";
    return report.plan_valid() ? "not_optimal" : "invalid";
}

Report check_plan(const Instance& instance, const Plan& plan, const CheckOptions& options) {
    if (instance.goals.size() != instance.starts.size())
        throw std::invalid_argument("check_plan: the instance has " +
                                    std::to_string(instance.starts.size()) + " starts but " +
                                    std::to_string(instance.goals.size()) + " goals");
    Report report;
    Checker(instance, plan, options, report).run();
    return report;
}

std::optional<Report> check_plan_motion(const Plan& plan, const CheckOptions& options,
                                        std::size_t max_cells) {
    long long max_x = 0, max_y = 0;
    for (const Path& p : plan.paths)
        for (Cell c : p) {
            max_x = std::max<long long>(max_x, c.x);
            max_y = std::max<long long>(max_y, c.y);
        }
    const long long width = max_x + 1, height = max_y + 1;
    if (width > Grid::kMaxSide || height > Grid::kMaxSide ||
        static_cast<unsigned long long>(width) * static_cast<unsigned long long>(height) >
            std::min<unsigned long long>(max_cells, Grid::kMaxCells))
        return std::nullopt;
    Instance instance;
    instance.grid = Grid(static_cast<int>(width), static_cast<int>(height));
    for (const Path& p : plan.paths) {
        instance.starts.push_back(p.empty() ? Cell{0, 0} : p.front());
        instance.goals.push_back(p.empty() ? Cell{0, 0} : p.back());
    }
    Report report = check_plan(instance, plan, options);
    // The grid holds every cell without a negative coordinate, so only those are out.
    for (Violation& v : report.violations)
        if (v.kind == ViolationKind::bounds && !v.agents.empty() && !v.cells.empty() && v.time)
            v.message = "bounds: " + agent_word(v.agents.front()) + " at " +
                        to_string(v.cells.front()) + " at t=" + std::to_string(*v.time) +
                        " has a negative coordinate";
    return report;
}

}  // namespace mapfv
