// Report: success/runtime tables and plots per map, Table 1 style comparisons.
#include "bench/report.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "bench/external.hpp"
#include "bench/side_by_side.hpp"
#include "ct/solver_config.hpp"
#include "io/input_error.hpp"
#include "io/output_files.hpp"
#include "process/subprocess.hpp"

namespace hocbs::bench {

namespace fs = std::filesystem;

namespace {

// A map name as a file stem (they are already; this guards odd characters).
std::string stem(const std::string& s) {
    std::string out;
    for (char c : s)
        out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')
                   ? c
                   : '_';
    return out.empty() ? "map" : out;
}

std::string gp_quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

// Writes one report file (write_report checked first that none is its input).
void write_text(const fs::path& p, const std::string& text) {
    write_file_atomically(p.string(), text);
}

// Solver names in the order of the variant table, then the rest alphabetically.
std::vector<std::string> ordered_solvers(const std::set<std::string>& present) {
    std::vector<std::string> out;
    for (const std::string& n : variant_names())
        if (present.count(n)) out.push_back(n);
    for (const std::string& n : present)
        if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
    return out;
}

struct Cellstats {
    int runs = 0;
    int solved = 0;
    double runtime_sum = 0;
};

}  // namespace

std::vector<std::pair<std::string, std::string>> default_comparisons(
    const std::vector<RunRecord>& records) {
    std::set<std::string> present;
    for (const RunRecord& r : records) present.insert(r.solver);
    std::vector<std::pair<std::string, std::string>> out;
    const std::vector<std::string> solvers = ordered_solvers(present);
    for (const std::string& a : solvers) {
        const auto ca = config_from_name(a);
        if (!ca || ca->head_on) continue;
        for (const std::string& b : solvers) {
            const auto cb = config_from_name(b);
            if (!cb || !cb->head_on) continue;
            SolverConfig with_h = *ca;
            with_h.head_on = true;
            if (with_h == *cb) out.emplace_back(a, b);
        }
    }
    return out;
}

namespace {

// What the report is made of: per map, per solver, per k, the runs and how they went.
struct Tally {
    std::map<std::string, std::map<std::string, std::map<int, Cellstats>>> by_map;
    std::map<std::string, std::set<int>> ks;
    std::map<std::string, std::set<std::string>> solvers_of;
    int invalid = 0, crashed = 0, errors = 0;
};

Tally tally(const std::vector<RunRecord>& records) {
    Tally t;
    for (const RunRecord& r : records) {
        Cellstats& c = t.by_map[r.map][r.solver][r.k];
        ++c.runs;
        if (r.solved()) ++c.solved;
        c.runtime_sum += r.runtime_s;
        t.ks[r.map].insert(r.k);
        t.solvers_of[r.map].insert(r.solver);
        if (r.valid == "0") ++t.invalid;
        if (r.status == "crashed") ++t.crashed;
        if (r.status == "error") ++t.errors;
    }
    return t;
}

// Every file the report writes (gnuplot's included), checked before any is written:
// none may be the results it is made from.
void refuse_to_overwrite_results(const Tally& t, const ReportOptions& options) {
    std::vector<std::string> written;
    for (const char* name : {"report.md", "plots.gp", "gnuplot.log"})
        written.push_back((options.out_dir / name).string());
    for (const auto& [map, unused] : t.by_map)
        for (const char* kind : {".dat", "-success.png", "-runtime.png"})
            written.push_back((options.out_dir / (stem(map) + kind)).string());
    refuse_to_overwrite_inputs(written, {options.source});
}

// The head of the report: counts of runs, solved, invalid, crashed, and solved per variant.
void write_summary(std::ostream& md, const std::vector<RunRecord>& records, const Tally& t,
                   const ReportOptions& options) {
    const int invalid = t.invalid, crashed = t.crashed, errors = t.errors;
    md << "# Benchmark report\n\n";
    if (!options.source.empty()) md << "Results: `" << options.source << "`, ";
    int solved_total = 0;
    for (const RunRecord& r : records) solved_total += r.solved() ? 1 : 0;
    md << records.size() << " runs, " << solved_total
       << " solved (optimal, plan accepted by the validator)";
    md << ", " << invalid << " with an invalid plan, " << crashed << " crashed, " << errors
       << " errors.\n\n";
    if (invalid > 0)
        md << "**" << invalid
           << " plans were rejected by the validator: see the `violation` column.**\n\n";
    {
        // Over all maps: solved / runs per variant (e.g. "solves 62 of movingai-100").
        std::map<std::string, std::pair<int, int>> overall;
        std::set<std::string> present;
        for (const RunRecord& r : records) {
            auto& [solved, runs] = overall[r.solver];
            solved += r.solved() ? 1 : 0;
            ++runs;
            present.insert(r.solver);
        }
        md << "| variant | solved | runs |\n|---|---:|---:|\n";
        for (const std::string& v : ordered_solvers(present))
            md << "| " << v << " | " << overall[v].first << " | " << overall[v].second << " |\n";
        md << "\n";
    }
}

// Every variant side by side with another solver's runs in the same results (a section
// and a per-instance CSV each).
void write_side_by_side(std::ostream& md, const std::vector<RunRecord>& records,
                        const ReportOptions& options, ReportOutcome& outcome) {
    std::set<std::string> present;
    for (const RunRecord& r : records) present.insert(r.solver);
    if (present.count(cbsh2rtc_solver_name())) {
        for (const std::string& v : ordered_solvers(present)) {
            if (v == cbsh2rtc_solver_name()) continue;
            md << side_by_side_markdown(compare_solvers(records, cbsh2rtc_solver_name(), v));
            const std::string name = stem(v) + "-vs-" + stem(cbsh2rtc_solver_name()) + ".csv";
            refuse_to_overwrite_inputs({(options.out_dir / name).string()}, {options.source});
            write_text(options.out_dir / name,
                       side_by_side_csv(records, cbsh2rtc_solver_name(), v));
            outcome.files.push_back(name);
            md << "Per instance: [`" << name << "`](" << name << ") (a = " << cbsh2rtc_solver_name()
               << ", b = " << v << ").\n\n";
        }
    }
}

// A map's data file: k, then the success rate (%) and mean runtime (s) per solver.
void write_map_data(const std::string& map,
                    const std::map<std::string, std::map<int, Cellstats>>& per_solver,
                    const std::vector<std::string>& solvers, const std::set<int>& ks,
                    const ReportOptions& options, ReportOutcome& outcome) {
    const std::string s = stem(map);
    std::ostringstream dat;
    dat << "# agents";
    for (const std::string& v : solvers)
        dat << " \"" << v << " success%\" \"" << v << " runtime_s\"";
    dat << "\n";
    for (int k : ks) {
        dat << k;
        for (const std::string& v : solvers) {
            const auto it = per_solver.at(v).find(k);
            if (it == per_solver.at(v).end() || it->second.runs == 0) {
                dat << " - -";
            } else {
                dat << ' ' << fixed(100.0 * it->second.solved / it->second.runs, 2) << ' '
                    << fixed(it->second.runtime_sum / it->second.runs, 4);
            }
        }
        dat << "\n";
    }
    write_text(options.out_dir / (s + ".dat"), dat.str());
    outcome.files.push_back(s + ".dat");
}

// A map's two plots (success rate, runtime) in the gnuplot script.
void write_map_plots(std::ostream& gp, const std::string& map,
                     const std::vector<std::string>& solvers) {
    const std::string s = stem(map);
    for (int plot = 0; plot < 2; ++plot) {
        const bool success = plot == 0;
        gp << "\nset output " << gp_quote(s + (success ? "-success.png" : "-runtime.png")) << "\n";
        gp << "set title "
           << gp_quote(map + (success ? ": success rate"
                                      : ": average runtime (unsolved runs count their runtime)"))
           << "\n";
        gp << "set ylabel " << gp_quote(success ? "solved (%)" : "runtime (s)") << "\n";
        gp << (success ? "unset logscale y\nset yrange [0:105]\n"
                       : "set logscale y\nset autoscale y\n");
        gp << "plot ";
        for (std::size_t i = 0; i < solvers.size(); ++i) {
            gp << (i ? ", \\\n     " : "") << gp_quote(s + ".dat")
               << " using 1:" << (success ? 2 + 2 * i : 3 + 2 * i) << " with linespoints title "
               << gp_quote(solvers[i]);
        }
        gp << "\n";
    }
}

// A map's section: its plots and the solved/runs table per k and solver.
void write_map_tables(std::ostream& md, const std::string& map,
                      const std::map<std::string, std::map<int, Cellstats>>& per_solver,
                      const std::vector<std::string>& solvers, const std::set<int>& ks) {
    const std::string s = stem(map);
    md << "## " << map << "\n\n";
    md << "![" << map << " success rate](" << s << "-success.png) ![" << map << " runtime](" << s
       << "-runtime.png)\n\n";
    md << "Solved / runs:\n\n| agents |";
    for (const std::string& v : solvers) md << ' ' << v << " |";
    md << "\n|---:|";
    for (std::size_t i = 0; i < solvers.size(); ++i) md << "---:|";
    md << "\n";
    for (int k : ks) {
        md << "| " << k << " |";
        for (const std::string& v : solvers) {
            const auto it = per_solver.at(v).find(k);
            if (it == per_solver.at(v).end())
                md << " - |";
            else
                md << ' ' << it->second.solved << '/' << it->second.runs << " |";
        }
        md << "\n";
    }
    md << "| total |";
    for (const std::string& v : solvers) {
        int solved = 0, runs = 0;
        for (const auto& [k, c] : per_solver.at(v)) {
            solved += c.solved;
            runs += c.runs;
        }
        md << " **" << solved << "/" << runs << "** |";
    }
    md << "\n\n";
}

// Table 1 style (the paper's): on one map, the instances (scen, k) solved by both A
// and B, with their average runtime and CT nodes per k.
void write_table1(std::ostream& md, const std::vector<RunRecord>& records, const std::string& map,
                  const std::string& a, const std::string& b, const std::set<int>& ks) {
    std::map<std::string, const RunRecord*> solved_a, solved_b;
    for (const RunRecord& r : records) {
        if (r.map != map || !r.solved()) continue;
        const std::string inst = r.scen + "|" + std::to_string(r.k);
        if (r.solver == a) solved_a[inst] = &r;
        if (r.solver == b) solved_b[inst] = &r;
    }
    struct Acc {
        int cases = 0;
        double rt_a = 0, rt_b = 0, n_a = 0, n_b = 0;
    };
    std::map<int, Acc> acc;
    for (const auto& [inst, ra] : solved_a) {
        const auto it = solved_b.find(inst);
        if (it == solved_b.end()) continue;
        Acc& x = acc[ra->k];
        ++x.cases;
        x.rt_a += ra->runtime_s;
        x.rt_b += it->second->runtime_s;
        x.n_a += static_cast<double>(ra->ct_expanded);
        x.n_b += static_cast<double>(it->second->ct_expanded);
    }
    md << "### " << a << " vs " << b << " (as the paper's Table 1)\n\n";
    md << "Instances solved by both; average runtime (s) and CT nodes expanded.\n\n";
    md << "| Agents | Cases | " << a << " Runtime | " << a << " Nodes | " << b << " Runtime | " << b
       << " Nodes |\n|---:|---:|---:|---:|---:|---:|\n";
    for (int k : ks) {
        const auto it = acc.find(k);
        if (it == acc.end()) {
            md << "| " << k << " | 0 | - | - | - | - |\n";
            continue;
        }
        const Acc& x = it->second;
        md << "| " << k << " | " << x.cases << " | " << fixed(x.rt_a / x.cases, 3) << " | "
           << fixed(x.n_a / x.cases, 2) << " | " << fixed(x.rt_b / x.cases, 3) << " | "
           << fixed(x.n_b / x.cases, 2) << " |\n";
    }
    md << "\n";
}

// Renders the plots with gnuplot, as a subprocess in out_dir (unless asked not to).
void run_gnuplot(const Tally& t, const ReportOptions& options, ReportOutcome& outcome) {
    if (options.gnuplot.empty()) {
        outcome.note =
            "gnuplot not run (as asked): run `gnuplot plots.gp` in " + options.out_dir.string();
    } else {
        const std::string dir = options.out_dir.string();
        process::Command command;
        command.argv = {options.gnuplot, "plots.gp"};
        command.search_path = true;
        command.stdout_file = command.stderr_file = options.out_dir / "gnuplot.log";
        command.working_dir = options.out_dir;
        command.deadline_s = 300;  // a dozen small plots take a second or two
        const process::Outcome run = process::run(command);
        if (!run.signaled && run.code == 127) {
            outcome.note = "gnuplot (" + options.gnuplot +
                           ") is not installed: wrote the .dat files and plots.gp; install "
                           "gnuplot-nox and run "
                           "`gnuplot plots.gp` in " +
                           dir;
        } else if (!run.exited_ok()) {
            outcome.note = std::string("gnuplot failed") +
                           (run.timed_out ? " (stopped after 300 s)" : "") + ": see " +
                           (options.out_dir / "gnuplot.log").string();
        } else {
            outcome.plotted = true;
            for (const auto& [map, unused] : t.by_map) {
                outcome.files.push_back(stem(map) + "-success.png");
                outcome.files.push_back(stem(map) + "-runtime.png");
            }
        }
    }
}

}  // namespace

ReportOutcome write_report(const std::vector<RunRecord>& records, const ReportOptions& options) {
    ReportOutcome outcome;
    std::error_code ec;
    fs::create_directories(options.out_dir, ec);
    if (ec) throw InputError(options.out_dir.string(), 0, "cannot create folder: " + ec.message());
    const Tally t = tally(records);
    const auto comparisons =
        options.compare.empty() ? default_comparisons(records) : options.compare;
    refuse_to_overwrite_results(t, options);

    std::ostringstream md;
    write_summary(md, records, t, options);
    write_side_by_side(md, records, options, outcome);
    std::ostringstream gp;
    gp << "# gnuplot script written by hocbs bench report; run: gnuplot plots.gp\n"
          "set terminal pngcairo size 800,500 noenhanced\n"
          "set datafile missing \"-\"\n"
          "set key outside right\n"
          "set grid\n"
          "set xlabel \"agents\"\n";
    for (const auto& [map, per_solver] : t.by_map) {
        const std::vector<std::string> solvers = ordered_solvers(t.solvers_of.at(map));
        const std::set<int>& ks = t.ks.at(map);
        write_map_data(map, per_solver, solvers, ks, options, outcome);
        write_map_plots(gp, map, solvers);
        write_map_tables(md, map, per_solver, solvers, ks);
        for (const auto& [a, b] : comparisons)
            if (per_solver.count(a) && per_solver.count(b))
                write_table1(md, records, map, a, b, ks);
    }
    write_text(options.out_dir / "plots.gp", gp.str());
    outcome.files.push_back("plots.gp");
    run_gnuplot(t, options, outcome);
    if (!outcome.plotted) md << "_Plots not rendered: " << outcome.note << "._\n";
    write_text(options.out_dir / "report.md", md.str());
    outcome.files.insert(outcome.files.begin(), "report.md");
    return outcome;
}

}  // namespace hocbs::bench
