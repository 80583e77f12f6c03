// validator-bench-gen: writes a large valid instance and plan for the validator speed
// benchmark (scripts/bench-validator): a solid block of agents sliding around a square
// on a big open map, so that almost every step is a following move.
//   validator-bench-gen OUTDIR [--agents N] [--steps T] [--check]
// writes OUTDIR/bench.map, bench.scen, bench.json and bench-lacam.txt; --check also
// times check_plan in this process and prints agent-steps per second.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "mapfv/mapfv.hpp"

namespace {

void write_file(const std::filesystem::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + p.string());
}

int usage() {
    std::cerr << "usage: validator-bench-gen OUTDIR [--agents N] [--steps T] [--check]\n";
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace mapfv;
    if (argc < 2) return usage();
    const std::filesystem::path out = argv[1];
    int agents = 1000, steps = 2000;
    bool check = false;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--agents" && i + 1 < argc)
            agents = std::atoi(argv[++i]);
        else if (a == "--steps" && i + 1 < argc)
            steps = std::atoi(argv[++i]);
        else if (a == "--check")
            check = true;
        else
            return usage();
    }
    if (agents < 1 || steps < 1) return usage();
    try {
        std::filesystem::create_directories(out);
        const int bw = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(agents))));
        const int bh = (agents + bw - 1) / bw;
        const int side = std::min(99, steps);  // the square the block slides around
        const int margin = 8;
        const int w = bw + side + 2 * margin, h = bh + side + 2 * margin;
        Instance in;
        in.grid = Grid(w, h);
        // Obstacles outside the swept area, deterministic.
        unsigned seed = 12345;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                seed = seed * 1103515245u + 12345u;
                const bool swept =
                    x >= margin && x < margin + bw + side && y >= margin && y < margin + bh + side;
                if (!swept && (seed >> 16) % 10 == 0) in.grid.set_symbol({x, y}, '@');
            }
        // The offset of the block at time t: right, down, left, up, side steps each.
        auto offset = [side](int t) {
            const int phase = t % (4 * side), leg = phase / side, s = phase % side;
            switch (leg) {
                case 0:
                    return Cell{s, 0};
                case 1:
                    return Cell{side, s};
                case 2:
                    return Cell{side - s, side};
                default:
                    return Cell{0, side - s};
            }
        };
        Plan plan;
        plan.status = "solved";
        for (int i = 0; i < agents; ++i) {
            const Cell base{margin + i % bw, margin + i / bw};
            Path p;
            p.reserve(static_cast<std::size_t>(steps) + 1);
            for (int t = 0; t <= steps; ++t) {
                const Cell o = offset(t);
                p.push_back({base.x + o.x, base.y + o.y});
            }
            in.starts.push_back(p.front());
            in.goals.push_back(p.back());
            plan.paths.push_back(std::move(p));
        }
        write_file(out / "bench.map", write_map(in.grid));
        write_file(out / "bench.scen", write_scen(in, "bench.map"));
        write_file(out / "bench.json", write_plan(plan, PlanFormat::json));
        WriteOptions wo;
        wo.map_file = "bench.map";
        write_file(out / "bench-lacam.txt", write_plan(plan, PlanFormat::lacam, wo));
        std::printf("wrote %s: %dx%d map, %d agents x %d steps\n", out.string().c_str(), w, h,
                    agents, steps);
        if (check) {
            double best = 1e9;
            Report r;
            for (int rep = 0; rep < 5; ++rep) {
                const auto t0 = std::chrono::steady_clock::now();
                r = check_plan(in, plan);
                best = std::min(
                    best,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            }
            if (!r.valid()) {
                std::cerr << "bench plan is invalid: " << r.violations.front().message << "\n";
                return 1;
            }
            std::printf("check_plan: %llu agent-steps in %.4f s (best of 5) = %.3g steps/s\n",
                        static_cast<unsigned long long>(r.steps), best,
                        static_cast<double>(r.steps) / best);
        }
    } catch (const std::exception& e) {
        std::cerr << "validator-bench-gen: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
