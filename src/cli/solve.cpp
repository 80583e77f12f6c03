// `hocbs solve`: solves an instance with one variant and writes the result. Limits
// hold in every phase, reading and writing included: the budget's clock starts before
// the input is read, every phase polls it, and a watchdog ends the process with the
// best lower bound if a phase cannot stop by itself (docs/input.md).
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>

#include <sys/stat.h>

#include "cbs/search.hpp"
#include "cli/commands.hpp"
#include "cli/numbers.hpp"
#include "cli/watchdog.hpp"
#include "ct/proof_log.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"
#include "io/output_files.hpp"
#include "io/plan_writers.hpp"

namespace hocbs::cli {

namespace {
struct SolveOptions {
    std::string map;
    std::string scen;
    int k = 0;
    double time_s = 60;
    std::string solver = default_variant();
    std::uint64_t seed = 0;
    long long node_limit = -1;
    long long memory_mb = 8192;
    std::string output;
    std::string paths;
    std::string certificate;
    std::string format = "json";
    std::string blocked = MapReadOptions{}.blocked;
    bool quiet = false;
};

std::string variant_list() {
    std::string out;
    for (const std::string& n : variant_names()) out += (out.empty() ? "" : ", ") + n;
    return out;
}

// The text of one output of `result`.
std::string render(PlanFormat format, const Result& result, const Instance& instance) {
    std::ostringstream out;
    write_plan(out, format, result, instance);
    return out.str();
}

// Writes -o and --paths. `instance` is null when the input was never read: then only
// the JSON result is written, with what is known (status, bound, the files).
void write_outputs(const SolveOptions& opt, const Result& result, const Instance* instance) {
    Instance stub;
    stub.map_file = opt.map;
    stub.scen_file = opt.scen;
    if (!opt.output.empty()) {
        std::string text = render(PlanFormat::kJson, result, instance ? *instance : stub);
        write_file_atomically(opt.output, text);
    }
    if (!opt.paths.empty() && instance)
        write_file_atomically(opt.paths,
                              render(*plan_format_from_name(opt.format), result, *instance));
}

void print_summary(const Result& result, bool unsafe) {
    std::cout << result.solver << ": " << to_string(result.status);
    if (result.status == SolveStatus::kOptimal)
        std::cout << " soc=" << result.soc << " makespan=" << result.makespan;
    else
        std::cout << " lower_bound=" << result.lower_bound;
    if (!result.reason.empty()) std::cout << " (" << result.reason << ")";
    std::cout << " runtime=" << result.runtime_s << "s ct_expanded=" << result.stats.ct_expanded
              << " ct_generated=" << result.stats.ct_generated
              << " ll_expanded=" << result.stats.ll_expanded;
    if (unsafe) std::cout << " [UNSAFE reproduction: may lose solutions]";
    std::cout << '\n';
}

// Sets the claim of an optimal, timeout or node_limit result's certificate; why there
// is none otherwise.
std::string claim_certificate(ProofLog& proof, const Result& result) {
    if (result.proof_tree != ProofLog::kMainTree)
        return "the search stopped before its first CT node";
    switch (result.status) {
        case SolveStatus::kOptimal:
            proof.claim_optimal(result.soc, result.plan);
            return "";
        case SolveStatus::kTimeout:
        case SolveStatus::kNodeLimit:
            proof.claim_lower_bound(result.lower_bound);
            return "";
        default:
            return std::string("a ") + to_string(result.status) + " result has none";
    }
}

// The certificate names the input files by their digests, computed by reading them
// again: refuse a pipe or FIFO up front.
void require_rereadable(const std::vector<std::string>& files, const std::string& option) {
    for (const std::string& f : files) {
        struct stat st {};
        if (::stat(f.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
            throw InputError(
                f, 0, option + " needs a regular file (its SHA-256 goes into the certificate)");
    }
}

int exit_code(SolveStatus status) {
    switch (status) {
        case SolveStatus::kOptimal:
            return kExitOk;
        case SolveStatus::kInfeasible:
            return kExitInfeasible;
        default:
            return kExitLimit;
    }
}
}  // namespace

Action add_solve(CLI::App& app) {
    auto opt = std::make_shared<SolveOptions>();
    CLI::App* sub = app.add_subcommand("solve", "Solve an instance optimally");
    sub->add_option("-m,--map", opt->map, "MovingAI .map file")->required();
    sub->add_option("-a,--agents", opt->scen, "MovingAI .scen file")->required();
    add_whole(sub, "-k,--num-agents", opt->k, "Number of agents (the first k rows)", agents_range())
        ->required();
    add_real(sub, "-t,--time-limit", opt->time_s, "Time limit in seconds, every phase included",
             seconds_range())
        ->capture_default_str();
    sub->add_option("--solver", opt->solver, "Variant: " + variant_list())->capture_default_str();
    add_whole(sub, "--seed", opt->seed,
              "Seed of the order among equal conflicts (each seed its own fixed order)",
              seed_range());
    add_whole(sub, "--node-limit", opt->node_limit, "Limit on CT nodes expanded",
              node_limit_range());
    add_whole(sub, "--memory-limit", opt->memory_mb,
              "Memory limit in MB (resident, the whole process)", memory_mb_range())
        ->capture_default_str();
    sub->add_option("-o,--output", opt->output, "Write the result as JSON to this file");
    sub->add_option("--paths", opt->paths, "Write the plan to this file (see --format)");
    sub->add_option("--certificate", opt->certificate,
                    "Write a certificate of the result (optimal or lower bound) for mapf-certify "
                    "(docs/certificates.md)");
    sub->add_option("--format", opt->format, "Plan format of --paths: json, lacam, cbsh, tracker")
        ->check(CLI::IsMember({"json", "lacam", "cbsh", "tracker"}))
        ->capture_default_str();
    sub->add_option("--blocked", opt->blocked, "Map characters that are obstacles")
        ->capture_default_str();
    sub->add_flag("-q,--quiet", opt->quiet, "Print nothing on stdout");
    return [opt] {
        Budget budget(opt->time_s, opt->memory_mb);
        std::string why;
        const std::optional<SolverConfig> config = config_from_name(opt->solver, &why);
        if (!config) {
            std::cerr << "hocbs: unknown solver '" << opt->solver << "': " << why
                      << " (the table: " << variant_list() << ")\n";
            return kExitBadInput;
        }
        refuse_to_overwrite_inputs({opt->output, opt->paths, opt->certificate},
                                   {opt->map, opt->scen});
        if (!opt->certificate.empty()) require_rereadable({opt->map, opt->scen}, "--certificate");
        // Room to write the result when memory runs out (address space, under ulimit -v).
        // Released on every way out, a read error's exception too.
        std::unique_ptr<void, decltype(&std::free)> reserve(std::malloc(std::size_t{32} << 20),
                                                            &std::free);
        // Set once the instance is read, for the watchdog.
        std::shared_ptr<const Instance> published;
        std::mutex published_lock;
        auto fallback_result = [&](SolveStatus status, const std::string& reason) {
            Result r;
            r.solver = config->name();
            r.status = status;
            r.lower_bound = budget.lower_bound();
            r.runtime_s = budget.elapsed_s();
            r.reason = reason;
            return r;
        };
        std::optional<Watchdog> watchdog;
        try {
            watchdog.emplace(
                budget,
                [&](LimitKind kind) {
                    std::shared_ptr<const Instance> inst;
                    {
                        std::lock_guard<std::mutex> lock(published_lock);
                        inst = published;
                    }
                    const Result r =
                        fallback_result(kind == LimitKind::kTime ? SolveStatus::kTimeout
                                                                 : SolveStatus::kMemoryLimit,
                                        std::string(kind == LimitKind::kTime ? "time" : "memory") +
                                            " limit passed its slack; stopped by the watchdog");
                    write_outputs(*opt, r, inst.get());
                    if (!opt->quiet) print_summary(r, config->is_unsafe());
                },
                kExitLimit);
        } catch (const std::system_error&) {
            // No thread to spare: the limits still hold wherever the budget is polled.
        }
        Result result;
        std::shared_ptr<const Instance> instance;
        std::optional<ProofLog> proof;  // with --certificate
        std::string no_certificate;     // why none is written
        try {
            instance = std::make_shared<const Instance>(
                read_instance(opt->map, opt->scen, opt->k, MapReadOptions{opt->blocked}));
            {
                std::lock_guard<std::mutex> lock(published_lock);
                published = instance;
            }
            Limits limits;
            limits.budget = &budget;
            if (opt->node_limit >= 0) limits.node_limit = opt->node_limit;
            limits.seed = opt->seed;
            limits.leave_memory_to_exit = true;  // the process ends after writing the result
            if (!opt->certificate.empty()) {
                proof.emplace(*instance, opt->blocked);
                limits.proof = &*proof;
            }
            result = solve(*instance, *config, limits);
            if (proof) no_certificate = claim_certificate(*proof, result);
        } catch (const std::bad_alloc&) {
            reserve.reset();
            result =
                fallback_result(SolveStatus::kMemoryLimit, "out of memory (an allocation failed)");
            no_certificate = "a memory_limit result has none";
        }
        reserve.reset();
        {
            std::unique_lock<std::timed_mutex> lock;
            if (watchdog) lock = watchdog->claim_output();
            write_outputs(*opt, result, instance.get());
            if (proof && proof->has_claim())
                write_file_atomically(opt->certificate,
                                      [&](const std::function<void(std::string_view)>& sink) {
                                          proof->write(sink, "hocbs 0.1.0 " + config->name());
                                      });
        }
        if (!opt->quiet) print_summary(result, config->is_unsafe());
        if (proof && !opt->quiet) {
            if (!proof->has_claim())
                std::cout << "no certificate: " << no_certificate << '\n';
            else
                std::cout << "certificate: " << opt->certificate << " (" << proof->records()
                          << " records)\n";
        }
        return exit_code(result.status);
    };
}

}  // namespace hocbs::cli
