// Side-by-side comparison of two solvers' runs on the same instances.
#include "bench/side_by_side.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace hocbs::bench {

std::string fixed(double v, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

namespace {

std::string run_text(const RunRecord& r) {
    return std::to_string(std::max(1LL, r.ct_expanded)) + " nodes, " + fixed(r.runtime_s, 3) + " s";
}

std::string mib(long long bytes) {
    return fixed(static_cast<double>(bytes) / (1 << 20), 1) + " MiB";
}

}  // namespace

SideBySide compare_solvers(const std::vector<RunRecord>& records, const std::string& a,
                           const std::string& b) {
    SideBySide s;
    s.a = a;
    s.b = b;
    // (map, scen, k) -> the runs of a and b.
    struct Pair {
        const RunRecord* a = nullptr;
        const RunRecord* b = nullptr;
    };
    std::map<std::tuple<std::string, std::string, int>, Pair> runs;
    for (const RunRecord& r : records) {
        if (r.solver != a && r.solver != b) continue;
        Pair& p = runs[{r.map, r.scen, r.k}];
        (r.solver == a ? p.a : p.b) = &r;
        (r.solver == a ? s.max_memory_a : s.max_memory_b) =
            std::max(r.solver == a ? s.max_memory_a : s.max_memory_b, r.peak_memory_bytes);
    }
    std::map<std::string, SideBySide::PerMap> maps;
    double log_nodes = 0, log_runtime = 0, log_memory = 0;
    int memory_pairs = 0;
    for (const auto& [key, p] : runs) {
        if (!p.a || !p.b) continue;
        const auto& [map, scen, k] = key;
        SideBySide::PerMap& m = maps[map];
        m.map = map;
        ++m.instances;
        ++s.instances;
        const bool sa = p.a->solved(), sb = p.b->solved();
        m.solved_a += sa;
        m.solved_b += sb;
        s.solved_a += sa;
        s.solved_b += sb;
        const std::string where = map + " " + scen + " k=" + std::to_string(k);
        if (sa && !sb)
            s.only_a.push_back(where + " (" + a + ": " + run_text(*p.a) + "; " + b + ": " +
                               p.b->status + ")");
        if (sb && !sa)
            s.only_b.push_back(where + " (" + b + ": " + run_text(*p.b) + "; " + a + ": " +
                               p.a->status + ")");
        if (!sa || !sb) continue;
        ++m.solved_both;
        ++s.solved_both;
        if (p.a->soc == p.b->soc)
            ++s.soc_agree;
        else
            s.soc_disagree.push_back(where + ": " + a + " soc " + std::to_string(p.a->soc) + ", " +
                                     b + " soc " + std::to_string(p.b->soc));
        log_nodes += std::log(static_cast<double>(std::max(1LL, p.b->ct_expanded))) -
                     std::log(static_cast<double>(std::max(1LL, p.a->ct_expanded)));
        log_runtime +=
            std::log(std::max(1e-3, p.b->runtime_s)) - std::log(std::max(1e-3, p.a->runtime_s));
        if (p.a->peak_memory_bytes > 0 && p.b->peak_memory_bytes > 0) {
            log_memory += std::log(static_cast<double>(p.b->peak_memory_bytes)) -
                          std::log(static_cast<double>(p.a->peak_memory_bytes));
            ++memory_pairs;
        }
    }
    for (auto& [name, m] : maps) s.maps.push_back(m);
    if (s.solved_both > 0) {
        s.geomean_nodes_ratio = std::exp(log_nodes / s.solved_both);
        s.geomean_runtime_ratio = std::exp(log_runtime / s.solved_both);
    }
    if (memory_pairs > 0) s.geomean_memory_ratio = std::exp(log_memory / memory_pairs);
    return s;
}

std::string side_by_side_csv(const std::vector<RunRecord>& records, const std::string& a,
                             const std::string& b) {
    std::map<std::tuple<std::string, std::string, int>,
             std::pair<const RunRecord*, const RunRecord*>>
        runs;
    for (const RunRecord& r : records) {
        if (r.solver != a && r.solver != b) continue;
        auto& p = runs[{r.map, r.scen, r.k}];
        (r.solver == a ? p.first : p.second) = &r;
    }
    std::ostringstream out;
    out << "map,scen,k";
    for (const std::string& side : {std::string("a"), std::string("b")})
        out << "," << side << "_status," << side << "_soc," << side << "_ct_expanded," << side
            << "_runtime_s," << side << "_peak_memory_bytes";
    out << "\n";
    for (const auto& [key, p] : runs) {
        if (!p.first || !p.second) continue;
        const auto& [map, scen, k] = key;
        out << csv_field(map) << "," << csv_field(scen) << "," << k;
        for (const RunRecord* r : {p.first, p.second})
            out << "," << (r->solved() ? std::string("solved") : r->status) << "," << r->soc << ","
                << r->ct_expanded << "," << fixed(r->runtime_s, 4) << "," << r->peak_memory_bytes;
        out << "\n";
    }
    return out.str();
}

std::string side_by_side_markdown(const SideBySide& s) {
    std::ostringstream md;
    md << "## " << s.b << " vs " << s.a << " (side by side)\n\n";
    md << "| map | instances | " << s.a << " solved | " << s.b
       << " solved | both |\n|---|---:|---:|---:|---:|\n";
    for (const SideBySide::PerMap& m : s.maps)
        md << "| " << m.map << " | " << m.instances << " | " << m.solved_a << " | " << m.solved_b
           << " | " << m.solved_both << " |\n";
    md << "| **total** | " << s.instances << " | **" << s.solved_a << "** | **" << s.solved_b
       << "** | " << s.solved_both << " |\n\n";
    md << "On the " << s.solved_both << " instances both solve: the SOC agrees on " << s.soc_agree;
    if (!s.soc_disagree.empty()) md << " (**" << s.soc_disagree.size() << " disagree**)";
    md << "; geometric mean of " << s.b << " over " << s.a << ": CT nodes expanded **"
       << fixed(s.geomean_nodes_ratio, 3) << "x**, runtime " << fixed(s.geomean_runtime_ratio, 3)
       << "x, peak memory " << fixed(s.geomean_memory_ratio, 3) << "x. Largest peak memory: " << s.a
       << " " << mib(s.max_memory_a) << ", " << s.b << " " << mib(s.max_memory_b) << ".\n\n";
    auto list = [&](const std::string& title, const std::vector<std::string>& items) {
        if (items.empty()) return;
        md << title << " (" << items.size() << "):\n\n";
        for (const std::string& i : items) md << "* " << i << "\n";
        md << "\n";
    };
    list("SOC disagreements", s.soc_disagree);
    list("Solved by " + s.a + " only", s.only_a);
    list("Solved by " + s.b + " only", s.only_b);
    return md.str();
}

}  // namespace hocbs::bench
