// `hocbs bench`: runs a suite (locally, -j N processes), or writes it as a job list for
// GNU parallel or a Slurm array; `bench run-one` runs one job of such a list, `bench
// merge` joins results, `bench report` writes plots and tables (src/bench/).
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>

#include "bench/distribute.hpp"
#include "bench/external.hpp"
#include "bench/jobs.hpp"
#include "bench/report.hpp"
#include "bench/results.hpp"
#include "bench/runner.hpp"
#include "cli/commands.hpp"
#include "cli/numbers.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"
#include "io/output_files.hpp"

namespace hocbs::cli {

namespace {

namespace fs = std::filesystem;
using namespace hocbs::bench;

struct BenchOptions {
    // bench SUITE
    std::string suite;
    std::string output;
    bool resume = false;
    int jobs = 1;
    std::string jobs_file;
    std::string slurm;
    std::string parts;
    std::string work_dir;
    std::string benchmarks;
    std::string hocbs;
    double time_limit = 0;
    std::vector<std::string> variants;
    int max_instances = 0;
    std::string certificates;  // folder for one certificate per run
    bool skip_unavailable = false;
    bool list = false;
    // run-one
    Job one;
    std::string one_output;
    // merge
    std::vector<std::string> merge_inputs;
    std::string merge_output;
    bool merge_in_place = false;
    // report
    std::string report_input;
    std::string report_dir;
    std::vector<std::string> compare;
    bool no_plots = false;
    std::string gnuplot = "gnuplot";
    std::string cbsh2rtc;  // a CBSH2-RTC binary to run beside the variants
};

// A program the benchmark is to run: it must be an executable file.
void require_program(const std::string& option, const std::string& path) {
    if (path.empty()) return;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec) || ::access(path.c_str(), X_OK) != 0)
        throw InputError(
            path, 0,
            option + ": not an executable file (build CBSH2-RTC first: docs/benchmarks.md)");
}

std::string self_path() {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("hocbs") : p.string();
}

void write_text(const std::string& path, const std::string& text) {
    write_file_atomically(path, text);
}

bool any_failure(const RunRecord& r) {
    return r.valid == "0" || r.status == "crashed" || r.status == "error";
}

// Loads the suite and its jobs, minus those already in the results when resuming.
std::vector<Job> load_jobs(const BenchOptions& o, std::size_t* skipped) {
    const Suite suite = read_suite(o.suite);
    ExpandOptions ex;
    ex.benchmarks_root =
        o.benchmarks.empty() ? default_benchmarks_root(fs::path(o.suite)) : fs::path(o.benchmarks);
    if (!o.work_dir.empty()) {
        ex.work_dir = o.work_dir;
    } else if (const fs::path repo = find_repo_root(fs::path(o.suite)); !repo.empty()) {
        ex.work_dir = repo / "build" / "bench-work";
    } else {
        ex.work_dir = fs::path(o.output.empty() ? "bench" : o.output).replace_extension(".work");
    }
    ex.skip_unavailable_variants = o.skip_unavailable;
    ex.time_limit_override = o.time_limit;
    ex.variants_override = o.variants;
    ex.max_instances = o.max_instances;
    require_program("--cbsh2rtc", o.cbsh2rtc);
    ex.cbsh2rtc = o.cbsh2rtc.empty() ? "" : fs::absolute(o.cbsh2rtc).lexically_normal().string();
    std::vector<std::string> warnings;
    std::vector<Job> jobs = expand_suite(suite, ex, &warnings);
    for (const std::string& w : warnings) std::cerr << "hocbs: " << o.suite << ": " << w << '\n';
    if (!o.certificates.empty()) {
        // One file per run, named by the run's identity (suite, instance, k, variant).
        for (Job& j : jobs) {
            std::string name;
            for (const char ch : j.key())
                name += std::isalnum(static_cast<unsigned char>(ch)) || ch == '+' ? ch : '_';
            j.certificate =
                (fs::absolute(o.certificates) / (name + ".cert")).lexically_normal().string();
        }
    }
    *skipped = 0;
    if (o.resume && !o.output.empty() && fs::exists(o.output)) {
        std::set<std::string> have;
        for (const RunRecord& r : read_results(o.output)) have.insert(r.key());
        const auto end = std::remove_if(jobs.begin(), jobs.end(),
                                        [&](const Job& j) { return have.count(j.key()) > 0; });
        *skipped = static_cast<std::size_t>(jobs.end() - end);
        jobs.erase(end, jobs.end());
    }
    return jobs;
}

int run_suite(const BenchOptions& o) {
    // The suite is the input; the results CSV is read too when resuming, and is
    // meant to be appended to, but never by a job list or the Slurm script.
    refuse_to_overwrite_inputs({o.output}, {o.suite});
    refuse_to_overwrite_inputs({o.jobs_file, o.slurm, o.slurm.empty() ? "" : o.slurm + ".jobs"},
                               {o.suite, o.output});
    std::size_t skipped = 0;
    const std::vector<Job> jobs = load_jobs(o, &skipped);
    if (o.list) {
        for (const Job& j : jobs) std::cout << j.key() << '\n';
        return kExitOk;
    }
    if (jobs.empty() && skipped == 0) {
        // A benchmark that runs nothing measures nothing (e.g. every variant skipped).
        std::cerr << "hocbs: " << o.suite << ": the suite expands to no runs\n";
        return kExitFailure;
    }
    const std::string parts = !o.parts.empty()    ? o.parts
                              : !o.output.empty() ? o.output + ".parts"
                                                  : std::string("bench-parts");
    const std::string hocbs = o.hocbs.empty() ? self_path() : o.hocbs;
    if (!o.jobs_file.empty() || !o.slurm.empty()) {
        std::string jobs_file = o.jobs_file;
        if (jobs_file.empty()) jobs_file = o.slurm + ".jobs";
        const std::string abs_parts = fs::absolute(parts).lexically_normal().string();
        write_text(jobs_file, job_list(jobs, hocbs, abs_parts));
        std::error_code ec;
        fs::create_directories(abs_parts, ec);
        std::cerr << "hocbs: wrote " << jobs.size() << " jobs to " << jobs_file;
        if (skipped) std::cerr << " (" << skipped << " already in " << o.output << ")";
        std::cerr << "; each writes one CSV into " << abs_parts << '\n';
        if (!o.slurm.empty()) {
            SlurmOptions so;
            so.job_name = "hocbs-" + read_suite(o.suite).name;
            so.jobs_file = fs::absolute(jobs_file).lexically_normal().string();
            so.parts_dir = abs_parts;
            so.num_jobs = jobs.size();
            for (const Job& j : jobs) {
                so.time_limit_s = std::max(so.time_limit_s, j.time_limit_s);
                so.memory_limit_mb = std::max(so.memory_limit_mb, j.memory_limit_mb);
            }
            write_text(o.slurm, slurm_script(so));
            std::cerr << "hocbs: wrote the Slurm array script " << o.slurm << " (sbatch " << o.slurm
                      << ")\n";
        }
        std::cerr << "hocbs: then: hocbs bench merge " << abs_parts
                  << (o.output.empty() ? std::string(" -o RESULTS.csv")
                                       : " " + o.output + " -o " + o.output + " --in-place")
                  << '\n';
        return kExitOk;
    }
    if (o.output.empty()) {
        std::cerr
            << "hocbs: bench: -o RESULTS.csv is required (or --jobs-file / --slurm / --list)\n";
        return kExitBadInput;
    }
    // Rows go to the file as runs finish (flushed), so an interrupted run can --resume.
    const bool append = o.resume && fs::exists(o.output) && fs::file_size(o.output) > 0;
    if (append) {
        const std::string text = read_file(o.output);
        if (text.substr(0, text.find('\n')) != csv_header())
            throw InputError(o.output, 1,
                             "the columns differ from this build's; merge it into a new file first "
                             "(hocbs bench merge " +
                                 o.output + " -o NEW.csv)");
        if (!text.empty() && text.back() != '\n') {
            std::ofstream fix(o.output, std::ios::binary | std::ios::app);
            fix << '\n';
        }
    }
    const fs::path parent = fs::path(o.output).parent_path();
    std::error_code ec;
    if (!parent.empty()) fs::create_directories(parent, ec);
    std::ofstream out(o.output, std::ios::binary | (append ? std::ios::app : std::ios::trunc));
    if (!out) throw InputError(o.output, 0, "cannot write file");
    if (!append) out << csv_header() << '\n' << std::flush;
    if (skipped)
        std::cerr << "hocbs: resuming: " << skipped << " runs already in " << o.output << '\n';

    const bool tty = ::isatty(2) != 0;
    std::size_t solved = 0, failures = 0;
    std::size_t last_done = static_cast<std::size_t>(-1);
    double last_print = -1e9;
    RunOptions ro;
    ro.parallel = o.jobs;
    ro.on_record = [&](const RunRecord& r) {
        out << csv_row(r) << '\n' << std::flush;
        if (r.solved()) ++solved;
        if (any_failure(r)) {
            ++failures;
            std::cerr << (tty ? "\r\033[K" : "") << "hocbs: " << r.status
                      << (r.valid == "0" ? " INVALID PLAN" : "") << ": " << r.key() << ": "
                      << (r.violation.empty() ? r.reason : r.violation) << '\n';
        }
    };
    ro.on_progress = [&](const Progress& p) {
        const bool final = p.done == p.total;
        if (tty) {
            std::cerr << "\r\033[K[bench] " << format_progress(p) << (final ? "\n" : "")
                      << std::flush;
        } else if ((p.done != last_done && p.elapsed_s - last_print >= 5) ||
                   (final && p.done != last_done)) {
            std::cerr << "[bench] " << format_progress(p) << '\n';
            last_print = p.elapsed_s;
            last_done = p.done;
        }
    };
    run_jobs(jobs, ro);
    std::cerr << "hocbs: " << jobs.size() << " runs: " << solved << " solved and validated, "
              << failures << " failed (invalid plan, crash or error); results in " << o.output
              << '\n';
    return failures ? kExitFailure : kExitOk;
}

int run_one(const BenchOptions& o) {
    refuse_to_overwrite_inputs({o.one_output, o.one.certificate},
                               {o.one.map_path, o.one.scen_path});
    Job job = o.one;
    if (job.map_name.empty()) job.map_name = fs::path(job.map_path).stem().string();
    if (job.scen.empty()) job.scen = job.scen_path;
    if (job.instance.empty()) job.instance = fs::path(job.scen_path).stem().string();
    if (job.suite.empty()) job.suite = "adhoc";
    require_program("--cbsh2rtc", job.external_bin);
    if (!job.external_bin.empty() && job.solver != cbsh2rtc_solver_name())
        throw InputError("--solver", 0,
                         "with --cbsh2rtc the solver is " + cbsh2rtc_solver_name() + ", not '" +
                             job.solver + "'");
    const RunRecord r = run_job(job, true);
    const std::string text = csv_header() + "\n" + csv_row(r) + "\n";
    if (o.one_output.empty() || o.one_output == "-") {
        std::cout << text;
    } else {
        // Write then rename: a part file either is complete or does not exist.
        const std::string tmp = o.one_output + ".tmp" + std::to_string(::getpid());
        write_text(tmp, text);
        fs::rename(tmp, o.one_output);
    }
    if (any_failure(r)) {
        std::cerr << "hocbs: " << r.status << ": " << r.key() << ": "
                  << (r.violation.empty() ? r.reason : r.violation) << '\n';
        return r.status == "error" ? kExitBadInput : kExitFailure;
    }
    return kExitOk;
}

int merge(const BenchOptions& o) {
    // Merging into one of the inputs replaces its rows: only when asked (--in-place).
    if (!o.merge_in_place) {
        std::vector<std::string> files;
        for (const std::string& in : o.merge_inputs) {
            if (fs::is_directory(in)) {
                for (const auto& e : fs::directory_iterator(in)) files.push_back(e.path().string());
            } else {
                files.push_back(in);
            }
        }
        for (const std::string& f : files)
            if (same_file(f, o.merge_output))
                throw InputError(
                    o.merge_output, 0,
                    "refusing to overwrite the input file " + f +
                        " (choose another -o, or --in-place to replace it with the merge)");
    }
    std::vector<std::vector<RunRecord>> lists;
    std::size_t files = 0;
    for (const std::string& in : o.merge_inputs) {
        if (fs::is_directory(in)) {
            std::vector<std::string> parts;
            for (const auto& e : fs::directory_iterator(in))
                if (e.is_regular_file() && e.path().extension() == ".csv")
                    parts.push_back(e.path().string());
            std::sort(parts.begin(), parts.end(), natural_less);
            for (const std::string& p : parts) {
                lists.push_back(read_results(p));
                ++files;
            }
        } else if (!fs::exists(in) && in == o.merge_output) {
            continue;  // "merge PARTS RESULTS.csv -o RESULTS.csv" the first time
        } else {
            lists.push_back(read_results(in));
            ++files;
        }
    }
    const std::vector<RunRecord> merged = merge_results(lists);
    const std::string tmp = o.merge_output + ".tmp" + std::to_string(::getpid());
    {
        const fs::path parent = fs::path(o.merge_output).parent_path();
        std::error_code ec;
        if (!parent.empty()) fs::create_directories(parent, ec);
        std::ofstream out(tmp, std::ios::binary);
        write_results(out, merged);
        if (!out) throw InputError(tmp, 0, "cannot write file");
    }
    fs::rename(tmp, o.merge_output);
    std::cerr << "hocbs: merged " << files << " files into " << merged.size()
              << " rows: " << o.merge_output << '\n';
    return kExitOk;
}

int report(const BenchOptions& o) {
    const std::vector<RunRecord> records = read_results(o.report_input);
    ReportOptions ro;
    ro.out_dir = o.report_dir;
    ro.source = o.report_input;
    ro.gnuplot = o.no_plots ? "" : o.gnuplot;
    for (const std::string& c : o.compare) {
        const auto comma = c.find(',');
        if (comma == std::string::npos || comma == 0 || comma + 1 == c.size()) {
            std::cerr << "hocbs: --compare expects A,B (two solver names), got '" << c << "'\n";
            return kExitBadInput;
        }
        ro.compare.emplace_back(c.substr(0, comma), c.substr(comma + 1));
    }
    const ReportOutcome outcome = write_report(records, ro);
    std::cout << "wrote";
    for (const std::string& f : outcome.files) std::cout << ' ' << f;
    std::cout << " in " << o.report_dir << '\n';
    if (!outcome.plotted) std::cerr << "hocbs: " << outcome.note << '\n';
    return kExitOk;
}

}  // namespace

Action add_bench(CLI::App& app) {
    auto o = std::make_shared<BenchOptions>();
    CLI::App* bench = app.add_subcommand(
        "bench", "Run a benchmark suite (instances/suites/*.json) and write one CSV row per run");
    bench->require_subcommand(0, 1);
    bench->add_option("suite", o->suite, "Suite file (JSON, see instances/suites/README.md)");
    bench->add_option("-o,--output", o->output, "Results CSV (rows are appended as runs finish)");
    bench->add_flag("--resume", o->resume, "Skip runs already in the results CSV");
    add_whole(bench, "-j,--jobs", o->jobs, "Runs at a time (one process each)",
              {1, 1024, "processes"})
        ->capture_default_str();
    bench->add_option("--jobs-file", o->jobs_file,
                      "Write the runs as a job list for GNU parallel instead of running them");
    bench->add_option("--slurm", o->slurm,
                      "Write a Slurm job-array script (and its job list FILE.jobs)");
    bench->add_option("--parts", o->parts,
                      "Folder for the job list's one-row CSVs (default: RESULTS.csv.parts)");
    bench->add_option("--hocbs", o->hocbs, "hocbs program named in job lists (default: this one)");
    bench->add_option(
        "--work-dir", o->work_dir,
        "Where generated instances are written (default: build/bench-work in the clone)");
    bench->add_option("--benchmarks", o->benchmarks,
                      "MovingAI data folder (default: $HOCBS_BENCHMARKS, else ../shared/benchmarks "
                      "beside the clone)");
    add_real(bench, "-t,--time-limit", o->time_limit, "Override the suite's time limit (seconds)",
             seconds_range());
    bench
        ->add_option("--variants", o->variants,
                     "Run these variants instead of the suite's (comma-separated)")
        ->delimiter(',');
    add_whole(bench, "--max-instances", o->max_instances,
              "At most N scenario files per pattern and k, and N seeds per generated entry (a "
              "quick subset)",
              {1, 1'000'000, "instances"});
    bench->add_option(
        "--certificates", o->certificates,
        "Write each run's certificate (optimal or lower bound) into this folder, one file per run "
        "(docs/certificates.md)");
    bench->add_flag("--skip-unavailable", o->skip_unavailable,
                    "Skip (with a warning) the suite's variants this build does not have");
    bench->add_flag("--list", o->list, "Print the runs (keys) and exit");
    bench->add_option("--cbsh2rtc", o->cbsh2rtc,
                      "A CBSH2-RTC binary (Jiaoyang-Li/CBSH2-RTC, built by you): run it beside the "
                      "variants on every "
                      "instance, alternating which goes first (scripts/bench-vs-cbsh2rtc)");

    CLI::App* one = bench->add_subcommand("run-one", "Run one job (a line of a --jobs-file list)");
    one->add_option("--map", o->one.map_path, "MovingAI .map file")->required();
    one->add_option("--scen", o->one.scen_path, "MovingAI .scen file")->required();
    add_whole(one, "-k", o->one.k, "Number of agents (the first k rows)", agents_range())
        ->required();
    one->add_option("--solver", o->one.solver, "Variant")->required();
    add_real(one, "--time-limit", o->one.time_limit_s, "Time limit in seconds", seconds_range())
        ->capture_default_str();
    add_whole(one, "--memory-limit", o->one.memory_limit_mb, "Memory limit in MB",
              memory_mb_range())
        ->capture_default_str();
    add_whole(one, "--seed", o->one.seed, "Seed of the order among equal conflicts", seed_range());
    one->add_option("--suite", o->one.suite, "Suite name (results column)");
    one->add_option("--map-name", o->one.map_name,
                    "Map name (results column; default: the map's stem)");
    one->add_option("--scen-name", o->one.scen, "Scenario as shown in results (default: --scen)");
    one->add_option("--instance", o->one.instance, "Instance id (default: the scenario's stem)");
    one->add_option("-o,--output", o->one_output,
                    "Write header + row to this CSV (default: stdout)");
    one->add_option("--certificate", o->one.certificate,
                    "Write the run's certificate to this file");
    one->add_option("--cbsh2rtc", o->one.external_bin,
                    "Run this CBSH2-RTC binary (--solver CBSH2-RTC)");

    CLI::App* mg =
        bench->add_subcommand("merge", "Merge results CSVs and folders of parts into one CSV");
    mg->add_option("inputs", o->merge_inputs, "CSV files or folders of *.csv")->required();
    mg->add_option("-o,--output", o->merge_output, "Merged CSV (one row per run; later inputs win)")
        ->required();
    mg->add_flag("--in-place", o->merge_in_place,
                 "Allow -o to be one of the inputs (replaced atomically by the merge, e.g. merge "
                 "PARTS R.csv -o "
                 "R.csv --in-place)");

    CLI::App* rep = bench->add_subcommand(
        "report", "Plots (PNG via gnuplot) and Markdown tables from a results CSV");
    rep->add_option("results", o->report_input, "Results CSV")->required();
    rep->add_option("-o,--output", o->report_dir, "Output folder")->required();
    rep->add_option(
        "--compare", o->compare,
        "A,B: a Table 1 style comparison of two variants (repeatable; default: each X with X+h)");
    rep->add_flag("--no-plots", o->no_plots,
                  "Write the gnuplot data and script but do not run gnuplot");
    rep->add_option("--gnuplot", o->gnuplot, "gnuplot program")->capture_default_str();

    return [o, one, mg, rep]() -> int {
        try {
            if (one->parsed()) return run_one(*o);
            if (mg->parsed()) return merge(*o);
            if (rep->parsed()) return report(*o);
            if (o->suite.empty()) {
                std::cerr << "hocbs: bench: a suite file is required (or one of run-one, merge, "
                             "report)\n";
                return kExitBadInput;
            }
            return run_suite(*o);
        } catch (const fs::filesystem_error& e) {
            return bad_input(e.what());
        } catch (const std::invalid_argument& e) {
            return bad_input(e.what());
        }
    };
}

}  // namespace hocbs::cli
