// Audit campaigns: the instances judged in order (in parallel when asked), per-case
// results, failure classes, shrinking, and the saved counterexample. See campaign.hpp.
#include "audit/campaign.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "audit/command_template.hpp"
#include "audit/validation.hpp"
#include "ct/proof_log.hpp"
#include "io/text_files.hpp"
#include "process/subprocess.hpp"

namespace hocbs::audit {

namespace fs = std::filesystem;

namespace {

Answer ask(const Solver& solver, const Instance& inst) {
    try {
        return solver(inst);
    } catch (const std::exception& e) {
        Answer a;
        a.kind = Answer::Kind::kCrash;
        a.detail = std::string("threw an exception: ") + e.what();
        return a;
    } catch (...) {
        Answer a;
        a.kind = Answer::Kind::kCrash;
        a.detail = "threw an exception";
        return a;
    }
}

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// One generated instance with every solver's judged answer.
struct Judged {
    TinyCase tc;
    bool skipped_infeasible = false;
    std::vector<Check> checks;  // one per solver (empty when skipped)
    std::exception_ptr error;   // something outside the solvers threw
};

Judged judge(const std::vector<std::pair<std::string, Solver>>& solvers,
             const AuditOptions& options, std::size_t index) {
    Judged j;
    try {
        j.tc = tiny_case(options.seed, index, options.limits);
        const mapfv::OracleResult oracle = run_oracle(j.tc.instance);
        if (options.feasible_only && oracle.status == mapfv::OracleStatus::infeasible) {
            j.skipped_infeasible = true;
            return j;
        }
        for (const auto& solver : solvers)
            j.checks.push_back(check_answer(j.tc.instance, ask(solver.second, j.tc.instance),
                                            oracle, options.expectation));
    } catch (...) {
        j.error = std::current_exception();
    }
    return j;
}

// Calls make(i) for i = 0, 1, ... on up to `jobs` threads while may_start(i) allows
// it (one may_start call at a time, under the lock), and hands the results to
// take(i, result) in the order of i, on this thread; no new i is started once take
// returns false. Exceptions from `make` must be caught in
// it (they are part of its result).
template <class R>
void in_order(int jobs, const std::function<bool(std::size_t)>& may_start,
              const std::function<R(std::size_t)>& make,
              const std::function<bool(std::size_t, R&&)>& take) {
    if (jobs <= 1) {
        for (std::size_t i = 0; may_start(i); ++i)
            if (!take(i, make(i))) return;
        return;
    }
    std::mutex m;
    std::condition_variable cv;
    std::map<std::size_t, R> done;
    std::size_t next = 0;
    std::size_t end = static_cast<std::size_t>(-1);  // the first index not started
    bool stop = false;
    auto worker = [&] {
        for (;;) {
            std::size_t i = 0;
            {
                std::lock_guard lock(m);
                if (stop || next >= end) return;
                if (!may_start(next)) {
                    end = next;
                    cv.notify_all();
                    return;
                }
                i = next++;
            }
            R r = make(i);
            std::lock_guard lock(m);
            done.emplace(i, std::move(r));
            cv.notify_all();
        }
    };
    std::vector<std::thread> threads;
    for (int t = 0; t < jobs; ++t) threads.emplace_back(worker);
    for (std::size_t want = 0;; ++want) {
        std::unique_lock lock(m);
        cv.wait(lock, [&] { return done.count(want) > 0 || want >= end; });
        if (done.count(want) == 0) break;
        R r = std::move(done.at(want));
        done.erase(want);
        lock.unlock();
        if (!take(want, std::move(r))) {
            std::lock_guard again(m);
            stop = true;
            break;
        }
    }
    for (std::thread& t : threads) t.join();
}

std::string instance_digest(const Instance& inst) {
    return sha256_hex(map_text(inst) + "\n" + scen_text(inst, "case.map")).substr(0, 16);
}

}  // namespace

AuditReport audit_solver(const Solver& solver, const AuditOptions& options) {
    return audit_solvers({{"solver", solver}}, options);
}

AuditReport audit_solvers(const std::vector<std::pair<std::string, Solver>>& solvers,
                          const AuditOptions& options) {
    const auto started = std::chrono::steady_clock::now();
    AuditReport report;
    report.asked = options.count;
    AuditProgress progress;
    progress.total = options.count;
    auto notify = [&] {
        progress.elapsed_s = seconds_since(started);
        if (options.on_progress) options.on_progress(progress);
    };
    auto may_start = [&](std::size_t i) {  // one call at a time (in_order)
        if (i >= options.count) return false;
        if (options.time_budget_s > 0 && seconds_since(started) > options.time_budget_s) {
            report.budget_exhausted = true;
            return false;
        }
        return true;
    };
    std::map<std::string, std::size_t> class_index;  // "solver\tverdict" -> counterexamples[i]
    std::exception_ptr error;
    auto take = [&](std::size_t, Judged&& j) {
        if (j.error) {
            error = j.error;
            return false;
        }
        ++report.tried;
        bool failed = false;
        if (j.skipped_infeasible) {
            ++report.skipped_infeasible;
            report.skipped += solvers.size();
        }
        const std::string digest = instance_digest(j.tc.instance);
        auto record = [&](const std::string& name, Verdict v, const std::string& message,
                          const Check* c) {
            CaseResult r;
            r.seed = j.tc.seed;
            r.index = j.tc.index;
            r.kind = j.tc.kind;
            r.digest = digest;
            r.agents = j.tc.instance.num_agents();
            r.width = j.tc.instance.grid.width();
            r.height = j.tc.instance.grid.height();
            r.solver = name;
            r.verdict = v;
            r.message = message;
            if (c) {
                if (c->answer.kind == Answer::Kind::kPlan && c->report.valid())
                    r.soc = c->report.soc;
                if (c->oracle.status == mapfv::OracleStatus::optimal) r.optimum = c->oracle.soc;
                r.runtime_s = c->answer.runtime_s;
            }
            report.cases.push_back(std::move(r));
        };
        if (j.skipped_infeasible)
            for (const auto& s : solvers)
                record(s.first, Verdict::kSkipped, "no solution (skipped: feasible instances only)",
                       nullptr);
        for (std::size_t s = 0; s < j.checks.size(); ++s) {
            Check& check = j.checks[s];
            const std::string& name = solvers[s].first;
            record(name, check.verdict, check.message, &check);
            switch (check.verdict) {
                case Verdict::kPassed:
                    ++report.passed;
                    break;
                case Verdict::kTimeout:
                    ++report.timeouts;
                    break;
                case Verdict::kSkipped:
                    ++report.skipped;
                    break;
                default:
                    ++report.failures;
                    break;
            }
            if (!is_failure(check.verdict)) continue;
            failed = true;
            ++report.failures_by_class[to_string(check.verdict)];
            const std::string key = name + "\t" + to_string(check.verdict);
            if (const auto it = class_index.find(key); it != class_index.end()) {
                ++report.counterexamples[it->second].occurrences;
                continue;
            }
            if (!options.keep_going && !report.counterexamples.empty()) continue;
            class_index.emplace(key, report.counterexamples.size());
            Counterexample ce;
            ce.solver = name;
            ce.original = j.tc;
            ce.original_check = check;
            ce.instance = j.tc.instance;
            ce.check = std::move(check);
            report.counterexamples.push_back(std::move(ce));
        }
        progress.done = report.tried;
        progress.passed = report.passed;
        progress.timeouts = report.timeouts;
        progress.skipped = report.skipped;
        progress.failures = report.failures;
        notify();
        if (failed && !options.keep_going) {
            report.stopped_at_failure = true;
            return false;
        }
        return true;
    };
    in_order<Judged>(
        std::max(1, options.jobs), may_start,
        [&](std::size_t i) { return judge(solvers, options, i); }, take);
    if (error) std::rethrow_exception(error);
    report.checking_s = seconds_since(started);

    // Shrinking: the first counterexample of each class, one after the other.
    if (options.shrink) {
        for (Counterexample& ce : report.counterexamples) {
            progress.shrinking = true;
            const Verdict wanted = ce.check.verdict;
            const Solver* solver = nullptr;
            for (const auto& s : solvers)
                if (s.first == ce.solver) solver = &s.second;
            int attempts = 0;
            const ShrinkResult sr = shrink(
                ce.original.instance,
                [&](const Instance& candidate) {
                    Check cc = check_answer(candidate, ask(*solver, candidate),
                                            run_oracle(candidate), options.expectation);
                    progress.done = static_cast<std::size_t>(++attempts);
                    notify();
                    if (cc.verdict != wanted) return false;
                    ce.check = std::move(cc);
                    return true;
                },
                options.shrink_options);
            ce.instance = sr.instance;
            ce.shrink_attempts = sr.attempts;
            ce.shrink_steps = sr.steps;
        }
    }
    report.elapsed_s = seconds_since(started);
    return report;
}

std::string AuditReport::nothing_checked() const {
    if (failures > 0 || tried > 0) return "";
    if (asked == 0) return "no instance was checked: --count is 0";
    return "no instance was checked: the time budget was spent before the first one";
}

std::string AuditReport::describe() const {
    std::ostringstream out;
    out << tried;
    if (tried != asked && !stopped_at_failure) out << " of " << asked;
    out << " instances: " << passed << " passed, " << timeouts << " timeouts, " << skipped
        << " skipped";
    if (skipped_infeasible > 0) out << " (" << skipped_infeasible << " without solution)";
    out << ", " << failures << " failed";
    if (!failures_by_class.empty()) {
        out << " (";
        bool first = true;
        for (const auto& [verdict, n] : failures_by_class) {
            out << (first ? "" : ", ") << n << ' ' << verdict;
            first = false;
        }
        out << ")";
    }
    if (checking_s > 0) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "; %.1f instances/s", throughput());
        out << buf;
    }
    if (budget_exhausted) out << " (time budget spent after " << tried << " of " << asked << ")";
    out << '\n';
    if (const std::string why = nothing_checked(); !why.empty()) out << why << '\n';
    for (const Counterexample& c : counterexamples) {
        const InstanceSize s = size_of(c.instance);
        out << "FAILED: " << c.solver << ": " << to_string(c.check.verdict) << ": "
            << c.check.message << '\n'
            << "first on case " << c.original.index << " of seed " << c.original.seed << " ("
            << to_string(c.original.kind) << ", " << c.original.instance.num_agents()
            << (c.original.instance.num_agents() == 1 ? " agent" : " agents") << " on "
            << c.original.instance.grid.num_free() << " free cells)";
        if (c.occurrences > 1) out << ", " << c.occurrences << " cases in all";
        out << "; shrunk in " << c.shrink_attempts << " attempts to " << s.agents << " agent"
            << (s.agents == 1 ? "" : "s") << " on " << s.free_cells
            << (s.free_cells == 1 ? " free cell (" : " free cells (") << c.instance.grid.width()
            << "x" << c.instance.grid.height() << "):\n"
            << "--- counterexample.map ---\n"
            << map_text(c.instance) << "--- counterexample.scen ---\n"
            << scen_text(c.instance, "counterexample.map");
    }
    return out.str();
}

std::vector<fs::path> write_counterexample(const Counterexample& c, const fs::path& dir,
                                           const std::string& stem,
                                           const std::string& replay_hint) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw std::runtime_error(dir.string() + ": cannot create directory");
    const std::string plan_suffix = "." + c.check.answer.output_name;
    const std::vector<std::string> suffixes = {".map",         ".scen",         plan_suffix,
                                               ".report.json", ".optimal.json", ".txt"};
    std::string prefix;
    for (int n = 1;; ++n) {
        prefix = n == 1 ? stem : stem + "-" + std::to_string(n);
        bool free = true;
        for (const std::string& s : suffixes) free = free && !fs::exists(dir / (prefix + s));
        if (free) break;
    }
    std::vector<fs::path> written;
    auto put = [&](const std::string& suffix, const std::string& text) {
        const fs::path p = dir / (prefix + suffix);
        write_text(p, text);
        written.push_back(p);
    };
    put(".map", map_text(c.instance));
    put(".scen", scen_text(c.instance, prefix + ".map"));
    const Answer& a = c.check.answer;
    if (!a.raw_output.empty())
        put(plan_suffix, a.raw_output);
    else if (a.kind == Answer::Kind::kPlan)
        put(plan_suffix, mapfv::write_plan(a.plan, mapfv::PlanFormat::json));
    if (a.kind == Answer::Kind::kPlan)
        put(".report.json", mapfv::report_to_json(c.check.report) + "\n");
    if (c.check.oracle.status == mapfv::OracleStatus::optimal)
        put(".optimal.json", mapfv::write_plan(c.check.oracle.plan, mapfv::PlanFormat::json));
    std::ostringstream txt;
    txt << "solver: " << c.solver << "\nverdict: " << to_string(c.check.verdict)
        << "\nwhat: " << c.check.message << "\nagents: " << c.instance.num_agents()
        << "\nfree cells: " << c.instance.grid.num_free()
        << "\noracle: " << mapfv::to_string(c.check.oracle.status);
    if (c.check.oracle.status == mapfv::OracleStatus::optimal)
        txt << " (optimal SOC " << c.check.oracle.soc << ")";
    txt << "\nfound on: case " << c.original.index << " of seed " << c.original.seed << " ("
        << to_string(c.original.kind) << "), first failure: " << to_string(c.original_check.verdict)
        << ": " << c.original_check.message << "\nshrunk: " << c.shrink_steps << " steps in "
        << c.shrink_attempts << " attempts\n";
    if (!replay_hint.empty())
        txt << "replay: " << replace_all(replay_hint, "{prefix}", (dir / prefix).string()) << '\n';
    put(".txt", txt.str());
    return written;
}

}  // namespace hocbs::audit
