// CBSH2-RTC runs in benchmarks: the command, the process (process/subprocess.hpp: a
// deadline, the peak memory), and reading its CSV and plan into a result row.
#include "bench/external.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <mapfv/check.hpp>
#include <mapfv/input_error.hpp>
#include <mapfv/plan.hpp>

#include "audit/validation.hpp"
#include "bench/runner.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"
#include "io/text_files.hpp"
#include "process/subprocess.hpp"

namespace hocbs::bench {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split_commas(const std::string& line) {
    std::vector<std::string> out;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, ',')) out.push_back(field);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
    std::size_t i = 0;
    while (i < s.size() && s[i] == ' ') ++i;
    return s.substr(i);
}

std::string format_seconds(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", s);
    return buf;
}

}  // namespace

const std::string& cbsh2rtc_solver_name() {
    static const std::string name = "CBSH2-RTC";
    return name;
}

std::vector<std::string> cbsh2rtc_argv(const Job& job, const std::string& csv_file,
                                       const std::string& paths_file) {
    return {job.external_bin,
            "-m",
            job.map_path,
            "-a",
            job.scen_path,
            "-k",
            std::to_string(job.k),
            "-t",
            format_seconds(job.time_limit_s),
            "-o",
            csv_file,
            "--outputPaths=" + paths_file,
            "-s",
            "1"};
}

RunRecord cbsh2rtc_record(const Job& job, const std::string& csv, const std::string& csv_name,
                          const std::string& paths, const std::string& paths_name) {
    RunRecord r = base_record(job);
    std::istringstream in(csv);
    std::string header, line, last;
    int line_no = 0, last_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        if (trim(line).empty()) continue;
        if (header.empty())
            header = line;
        else
            last = line, last_no = line_no;
    }
    if (header.empty()) throw InputError(csv_name, 0, "empty (not a CBSH2-RTC results file)");
    if (last.empty()) throw InputError(csv_name, line_no, "no result row after the header");
    const std::vector<std::string> names = split_commas(header), values = split_commas(last);
    std::map<std::string, std::string> field;
    for (std::size_t i = 0; i < names.size() && i < values.size(); ++i)
        field[trim(names[i])] = trim(values[i]);
    auto number = [&](const char* name) -> double {
        const auto it = field.find(name);
        if (it == field.end())
            throw InputError(
                csv_name, 1,
                "no column \"" + std::string(name) + "\" (not a CBSH2-RTC results file)");
        try {
            std::size_t used = 0;
            const double v = std::stod(it->second, &used);
            if (used != it->second.size() || !std::isfinite(v)) throw std::invalid_argument("");
            return v;
        } catch (const std::exception&) {
            throw InputError(
                csv_name, last_no,
                "column \"" + std::string(name) + "\" is \"" + it->second + "\", not a number");
        }
    };
    r.runtime_s = number("runtime");
    r.ct_expanded = std::llround(number("#high-level expanded"));
    r.ct_generated = std::llround(number("#high-level generated"));
    r.ll_expanded = std::llround(number("#low-level expanded"));
    const long long cost = std::llround(number("solution cost"));
    r.lower_bound = std::max<long long>(0, std::llround(number("min f value")));
    if (cost < 0) {
        r.status = "timeout";
        return r;
    }
    if (paths.empty()) {
        r.status = "error";
        r.reason = "it reports a solution cost of " + std::to_string(cost) +
                   " but wrote no paths (" + paths_name + ")";
        return r;
    }
    r.status = "optimal";
    r.soc = cost;
    r.lower_bound = cost;
    const Instance instance = read_instance(job.map_path, job.scen_path, job.k);
    mapfv::ReadOptions ro;
    ro.format = mapfv::PlanFormat::cbsh;
    const mapfv::Plan plan = mapfv::parse_plan(paths, paths_name, ro);
    mapfv::CheckOptions co;
    co.claimed_soc = cost;
    co.max_violations = 0;
    const mapfv::Report report = mapfv::check_plan(to_mapfv(instance), plan, co);
    r.valid = report.valid() ? "1" : "0";
    r.violation = first_violation(report);
    if (report.makespan) r.makespan = *report.makespan;
    return r;
}

RunRecord run_external(const Job& job) {
    std::string dir_template = (fs::temp_directory_path() / "hocbs-bench-XXXXXX").string();
    if (!::mkdtemp(dir_template.data()))
        throw std::runtime_error(std::string("mkdtemp: ") + std::strerror(errno));
    const fs::path dir = dir_template;
    const std::string csv = (dir / "result.csv").string(), paths = (dir / "paths.txt").string();
    const std::string out = (dir / "output.txt").string();
    RunRecord r = base_record(job);
    process::Command command;
    command.argv = cbsh2rtc_argv(job, csv, paths);
    command.stdout_file = command.stderr_file = out;
    command.deadline_s = job.time_limit_s + std::max(1.0, 0.1 * job.time_limit_s);
    const process::Outcome run = process::run(command);
    const double wall = run.runtime_s;
    try {
        if (run.timed_out) {
            r.status = "timeout";
            r.runtime_s = wall;
            r.reason =
                "killed after " + format_seconds(wall) + " s (it ran past its own time limit)";
        } else if (run.signaled) {
            r.status = "crashed";
            r.runtime_s = wall;
            r.reason = "killed by " + process::signal_name(run.code) + ": " + tail_lines(out, 3);
        } else if (!fs::exists(csv)) {
            r.status = "error";
            r.runtime_s = wall;
            r.reason = "exit status " + std::to_string(run.code) +
                       ", no results file: " + tail_lines(out, 3);
        } else {
            r = cbsh2rtc_record(job, read_small_file(csv), csv,
                                read_small_file(paths, std::size_t{1} << 30), paths);
        }
    } catch (const InputError& e) {
        r.status = "error";
        r.reason = e.what();
    } catch (const mapfv::InputError& e) {
        r.status = "error";
        r.reason = e.what();
    }
    r.peak_memory_bytes = run.peak_memory_bytes;
    std::error_code ec;
    fs::remove_all(dir, ec);
    return r;
}

}  // namespace hocbs::bench
