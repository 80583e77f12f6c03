// One solver run per child process (fork + pipe), N at a time, with a watchdog.
#include "bench/runner.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <map>
#include <sstream>
#include <stdexcept>

#include "audit/validation.hpp"
#include "bench/external.hpp"
#include "cbs/search.hpp"
#include "ct/proof_log.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"
#include "io/output_files.hpp"
#include "process/child_processes.hpp"

namespace hocbs::bench {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string hms(double s) {
    const long long t = std::llround(std::max(0.0, s));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", t / 3600, t / 60 % 60, t % 60);
    return buf;
}

struct Running {
    Job job;
    int fd = -1;
    std::string output;
    Clock::time_point started;
    bool killed = false;
};

void write_all(int fd, const std::string& s) {
    std::size_t off = 0;
    while (off < s.size()) {
        const ssize_t n = ::write(fd, s.data() + off, s.size() - off);
        if (n < 0) {
            if (errno == EINTR) continue;
            return;
        }
        off += static_cast<std::size_t>(n);
    }
}

}  // namespace

std::string host_name() {
    char buf[256] = {};
    if (::gethostname(buf, sizeof buf - 1) != 0) return "";
    return buf;
}

RunRecord base_record(const Job& job) {
    RunRecord r;
    r.suite = job.suite;
    r.map = job.map_name;
    r.scen = job.scen;
    r.instance = job.instance;
    r.k = job.k;
    r.solver = job.solver;
    r.time_limit_s = job.time_limit_s;
    r.host = host_name();
    return r;
}

RunRecord run_job(const Job& job, bool exiting) {
    if (!job.external_bin.empty()) return run_external(job);
    RunRecord r = base_record(job);
    try {
        std::string why;
        const std::optional<SolverConfig> config = config_from_name(job.solver, &why);
        if (!config) {
            r.status = "error";
            r.reason = "variant '" + job.solver + "' is not available in this build: " + why;
            return r;
        }
        const Instance instance = read_instance(job.map_path, job.scen_path, job.k);
        Limits limits;
        limits.time_s = job.time_limit_s;
        limits.memory_mb = job.memory_limit_mb;
        limits.seed = job.seed;
        limits.leave_memory_to_exit = exiting;
        std::optional<ProofLog> proof;
        if (!job.certificate.empty()) {
            proof.emplace(instance, MapReadOptions{}.blocked);
            limits.proof = &*proof;
        }
        const Result result = solve(instance, *config, limits);
        if (proof && result.proof_tree == ProofLog::kMainTree) {
            if (result.status == SolveStatus::kOptimal)
                proof->claim_optimal(result.soc, result.plan);
            else if (result.status == SolveStatus::kTimeout ||
                     result.status == SolveStatus::kNodeLimit)
                proof->claim_lower_bound(result.lower_bound);
            if (proof->has_claim()) {
                std::ostringstream text;
                proof->write(text, "hocbs 0.1.0 " + config->name());
                write_file_atomically(job.certificate, text.str());
            }
        }
        r.status = to_string(result.status);
        r.solver = result.solver.empty() ? job.solver : result.solver;
        r.soc = result.soc;
        r.makespan = result.makespan;
        r.lower_bound = result.lower_bound;
        r.runtime_s = result.runtime_s;
        r.reason = result.reason;
        const Stats& s = result.stats;
        r.ct_expanded = s.ct_expanded;
        r.ct_generated = s.ct_generated;
        r.ll_expanded = s.ll_expanded;
        r.ll_calls = s.ll_calls;
        r.classified = s.classified;
        r.split_on = s.split_on;
        r.peak_memory_bytes = s.peak_memory_bytes;
        if (result.status == SolveStatus::kOptimal) {
            const mapfv::Report report = validate_result(instance, result);
            r.valid = report.valid() ? "1" : "0";
            r.violation = first_violation(report);
        }
    } catch (const InputError& e) {
        r.status = "error";
        r.reason = e.what();
    } catch (const std::bad_alloc&) {
        r.status = "memory_limit";
        r.reason = "out of memory";
    }
    return r;
}

std::string format_progress(const Progress& p) {
    std::string out = std::to_string(p.done) + "/" + std::to_string(p.total) + " runs, " +
                      std::to_string(p.running) + " running, elapsed " + hms(p.elapsed_s) +
                      ", ETA ";
    out += p.eta_s < 0 ? std::string("?") : hms(p.eta_s);
    return out;
}

void run_jobs(const std::vector<Job>& jobs, const RunOptions& options) {
    const int parallel = std::max(1, options.parallel);
    const Clock::time_point start = Clock::now();
    std::deque<std::size_t> pending;
    for (std::size_t i = 0; i < jobs.size(); ++i) pending.push_back(i);
    std::map<pid_t, Running> running;
    std::size_t done = 0;
    Clock::time_point last_progress = start;

    auto progress = [&] {
        if (!options.on_progress) return;
        Progress p;
        p.done = done;
        p.total = jobs.size();
        p.running = running.size();
        p.elapsed_s = seconds_since(start);
        // Remaining runs at the mean time per finished run, shared by the processes.
        if (done > 0)
            p.eta_s =
                p.elapsed_s / static_cast<double>(done) * static_cast<double>(jobs.size() - done);
        options.on_progress(p);
        last_progress = Clock::now();
    };

    auto finish = [&](pid_t pid, int status) {
        Running& run = running.at(pid);
        RunRecord record;
        bool have = false;
        if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !run.output.empty()) {
            try {
                std::vector<RunRecord> rows =
                    parse_results(csv_header() + "\n" + run.output, "(run)");
                if (rows.size() == 1) {
                    record = std::move(rows[0]);
                    have = true;
                }
            } catch (const InputError&) {
            }
        }
        if (!have) {
            record = base_record(run.job);
            record.status = "crashed";
            record.runtime_s = seconds_since(run.started);
            if (run.killed)
                record.reason = "killed after " + hms(record.runtime_s) + " (hard limit)";
            else if (WIFSIGNALED(status))
                record.reason = std::string("killed by signal ") +
                                std::to_string(WTERMSIG(status)) + " (" +
                                strsignal(WTERMSIG(status)) + ")";
            else
                record.reason = "exit status " +
                                std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                                " without a result";
        }
        ::close(run.fd);
        children::remove(pid);
        running.erase(pid);
        ++done;
        if (options.on_record) options.on_record(record);
        progress();
    };

    progress();
    while (!pending.empty() || !running.empty()) {
        while (!pending.empty() && static_cast<int>(running.size()) < parallel) {
            const Job& job = jobs[pending.front()];
            pending.pop_front();
            int fds[2];
            if (::pipe(fds) != 0)
                throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
            std::fflush(nullptr);
            const pid_t parent = ::getpid();
            const pid_t pid = ::fork();
            if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
            if (pid == 0) {
                if (!children::die_with_parent(parent)) ::_exit(70);
                ::close(fds[0]);
                for (const auto& [other, r] : running) ::close(r.fd);
                int code = 0;
                try {
                    write_all(fds[1], csv_row(run_job(job, true)));
                } catch (...) {
                    code = 70;
                }
                ::close(fds[1]);
                ::_exit(code);  // no atexit handlers or stdio flushes of the parent's state
            }
            ::close(fds[1]);
            children::add(pid);
            Running r;
            r.job = job;
            r.fd = fds[0];
            r.started = Clock::now();
            running.emplace(pid, std::move(r));
        }
        // Read whatever the children wrote; a closed pipe means that child is done.
        std::vector<pollfd> polls;
        std::vector<pid_t> owners;
        for (const auto& [pid, r] : running) {
            polls.push_back({r.fd, POLLIN, 0});
            owners.push_back(pid);
        }
        const int ready = ::poll(polls.data(), polls.size(), 250);
        if (ready < 0 && errno != EINTR)
            throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
        for (std::size_t i = 0; ready > 0 && i < polls.size(); ++i) {
            if (!(polls[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            Running& r = running.at(owners[i]);
            char buf[4096];
            const ssize_t n = ::read(r.fd, buf, sizeof buf);
            if (n > 0) {
                r.output.append(buf, static_cast<std::size_t>(n));
            } else if (n == 0 || errno != EINTR) {
                int status = 0;
                while (::waitpid(owners[i], &status, 0) < 0 && errno == EINTR) {
                }
                finish(owners[i], status);
            }
        }
        // The watchdog.
        for (auto& [pid, r] : running) {
            const double hard =
                options.hard_limit_factor * r.job.time_limit_s + options.hard_limit_slack_s;
            if (!r.killed && seconds_since(r.started) > hard) {
                ::kill(pid, SIGKILL);
                r.killed = true;
            }
        }
        if (seconds_since(last_progress) >= 1.0) progress();
    }
}

}  // namespace hocbs::bench
