// Plan writers (json, lacam, cbsh, tracker).
#include "io/plan_writers.hpp"

#include <algorithm>
#include <ostream>

namespace hocbs {

std::optional<PlanFormat> plan_format_from_name(const std::string& name) {
    if (name == "json") return PlanFormat::kJson;
    if (name == "lacam") return PlanFormat::kLacam;
    if (name == "cbsh") return PlanFormat::kCbsh;
    if (name == "tracker") return PlanFormat::kTracker;
    return std::nullopt;
}

nlohmann::json result_to_json(const Result& r, const Instance& instance) {
    using nlohmann::json;
    const Stats& s = r.stats;
    json classified = json::object(), split_on = json::object();
    for (int c = 1; c < kNumConflictClasses; ++c) {
        classified[to_string(static_cast<ConflictClass>(c))] = s.classified[c];
        split_on[to_string(static_cast<ConflictClass>(c))] = s.split_on[c];
    }
    split_on["unclassified"] = s.split_on[0];
    json found = json::object();
    for (int k = 1; k < kNumConflictKinds; ++k)
        found[to_string(static_cast<ConflictKind>(k))] = s.reasoning_found[k];
    json stats = {
        {"ct_expanded", s.ct_expanded},
        {"ct_generated", s.ct_generated},
        {"ll_expanded", s.ll_expanded},
        {"ll_generated", s.ll_generated},
        {"ll_calls", s.ll_calls},
        {"mdds_built", s.mdds_built},
        {"time_low_level_s", s.time_low_level_s},
        {"time_mdd_s", s.time_mdd_s},
        {"time_conflicts_s", s.time_conflicts_s},
        {"time_heuristic_s", s.time_heuristic_s},
        {"time_head_on_s", s.time_head_on_s},
        {"time_reasoning_s", s.time_reasoning_s},
        {"reasoning_found", found},
        {"conflicts_classified", classified},
        {"conflicts_split_on", split_on},
        {"splits", s.splits},
        {"head_on_replans", s.head_on_replans},
        {"head_on_skipped", s.head_on_skipped},
        {"wdg_pair_solves", s.wdg_pair_solves},
        {"bypasses", s.bypasses},
        {"rectangle_late_on_schedule", s.rectangle_late_on_schedule},
        {"rectangle_late_guarded", s.rectangle_late_guarded},
        {"mdd_cache_hits", s.mdd_cache_hits},
        {"peak_memory_bytes", s.peak_memory_bytes},
    };
    json out = {
        {"status", to_string(r.status)},
        {"solver", r.solver},
        {"unsafe", r.solver.find("!unsafe") != std::string::npos},
        {"soc", r.soc},
        {"makespan", r.makespan},
        {"lower_bound", r.lower_bound},
        {"runtime_s", r.runtime_s},
        {"agents", instance.num_agents()},
        {"map_file", instance.map_file},
        {"scen_file", instance.scen_file},
        {"stats", stats},
    };
    if (!r.reason.empty()) out["reason"] = r.reason;
    json paths = json::array();
    for (const Path& path : r.plan) {
        json p = json::array();
        for (Cell c : path) {
            const Point q = instance.grid.point(c);
            p.push_back({q.x, q.y});
        }
        paths.push_back(p);
    }
    out["paths"] = paths;
    return out;
}

std::string tracker_actions(const Path& path, const Grid& grid) {
    std::string out;
    int end = static_cast<int>(path.size()) - 1;
    while (end > 0 && path[end - 1] == path[end]) --end;
    char run = 0;
    int count = 0;
    auto flush = [&] {
        if (count == 0) return;
        if (count > 1) out += std::to_string(count);
        out += run;
    };
    for (int t = 1; t <= end; ++t) {
        const Point a = grid.point(path[t - 1]);
        const Point b = grid.point(path[t]);
        const char action = b.x > a.x   ? 'r'
                            : b.x < a.x ? 'l'
                            : b.y > a.y ? 'd'
                            : b.y < a.y ? 'u'
                                        : 'w';
        if (action != run) {
            flush();
            run = action;
            count = 0;
        }
        ++count;
    }
    flush();
    return out;
}

void write_plan(std::ostream& out, PlanFormat format, const Result& r, const Instance& inst) {
    const Grid& grid = inst.grid;
    auto xy = [&](Cell c) {
        const Point p = grid.point(c);
        return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
    };
    switch (format) {
        case PlanFormat::kJson:
            out << result_to_json(r, inst).dump(2) << '\n';
            break;
        case PlanFormat::kLacam: {
            std::string map_name = inst.map_file;
            if (const auto slash = map_name.find_last_of('/'); slash != std::string::npos)
                map_name = map_name.substr(slash + 1);
            out << "agents=" << inst.num_agents() << "\nmap_file=" << map_name << "\nsolver=hocbs-"
                << r.solver << "\nsolved=" << (r.plan.empty() ? 0 : 1) << "\nsoc=" << r.soc
                << "\nsoc_lb=" << r.lower_bound << "\nmakespan=" << r.makespan
                << "\ncomp_time=" << static_cast<long long>(r.runtime_s * 1000) << "\nstarts=";
            for (Cell c : inst.starts) out << xy(c) << ',';
            out << "\ngoals=";
            for (Cell c : inst.goals) out << xy(c) << ',';
            out << "\nsolution=\n";
            std::size_t horizon = 0;
            for (const Path& p : r.plan) horizon = std::max(horizon, p.size());
            for (std::size_t t = 0; t < horizon; ++t) {
                out << t << ':';
                for (const Path& p : r.plan) out << xy(cell_at(p, static_cast<int>(t))) << ',';
                out << '\n';
            }
            break;
        }
        case PlanFormat::kCbsh:
            for (std::size_t a = 0; a < r.plan.size(); ++a) {
                out << "Agent " << a << ": ";
                for (Cell c : r.plan[a]) {
                    const Point p = grid.point(c);
                    out << "(" << p.y << "," << p.x << ")->";
                }
                out << '\n';
            }
            break;
        case PlanFormat::kTracker:
            for (const Path& p : r.plan) out << tracker_actions(p, grid) << '\n';
            break;
    }
}

}  // namespace hocbs
