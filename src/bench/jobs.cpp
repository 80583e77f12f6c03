// A suite's expansion into jobs (jobs.hpp): glob matching, {k}/{i} substitution,
// generated instances written once, variants checked, CBSH2-RTC runs interleaved.
#include "bench/jobs.hpp"

#include <fnmatch.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <set>
#include <stdexcept>

#include "audit/command_template.hpp"
#include "bench/external.hpp"
#include "ct/solver_config.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"

namespace hocbs::bench {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

bool has_glob(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

std::string missing_data_hint(const fs::path& root) {
    return " (benchmark root " + root.string() +
           ": set HOCBS_BENCHMARKS to the folder holding movingai/ and warehouse-cbs/; the "
           "MovingAI "
           "maps and scenarios can be downloaded from "
           "https://movingai.com/benchmarks/mapf/index.html)";
}

void write_atomically(const Instance& inst, const fs::path& map, const fs::path& scen) {
    // Write to unique temporaries and rename, so that concurrent expansions (GNU
    // parallel jobs on several hosts sharing the folder) never read a half-written file.
    const std::string tag = ".tmp" + std::to_string(::getpid());
    const fs::path map_tmp = map.string() + tag;
    const fs::path scen_tmp = scen.string() + tag;
    {
        std::ofstream out(map_tmp, std::ios::binary);
        write_map(out, inst.grid);
        if (!out) throw InputError(map_tmp.string(), 0, "cannot write file");
    }
    {
        std::ofstream out(scen_tmp, std::ios::binary);
        write_scen(out, inst, map.filename().string());
        if (!out) throw InputError(scen_tmp.string(), 0, "cannot write file");
    }
    fs::rename(map_tmp, map);
    fs::rename(scen_tmp, scen);
}

}  // namespace

bool natural_less(const std::string& a, const std::string& b) {
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (std::isdigit(static_cast<unsigned char>(a[i])) &&
            std::isdigit(static_cast<unsigned char>(b[j]))) {
            std::size_t ie = i, je = j;
            while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
            while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
            std::string_view na(a.data() + i, ie - i), nb(b.data() + j, je - j);
            while (na.size() > 1 && na.front() == '0') na.remove_prefix(1);
            while (nb.size() > 1 && nb.front() == '0') nb.remove_prefix(1);
            if (na.size() != nb.size()) return na.size() < nb.size();
            if (na != nb) return na < nb;
            i = ie;
            j = je;
        } else {
            if (a[i] != b[j]) return a[i] < b[j];
            ++i;
            ++j;
        }
    }
    return a.size() - i < b.size() - j;
}

std::string Job::key() const {
    return map_name + "|" + scen + "|" + std::to_string(k) + "|" + solver;
}

fs::path find_repo_root(const fs::path& path) {
    std::error_code ec;
    fs::path p = fs::absolute(path, ec);
    if (ec) return {};
    if (!fs::is_directory(p, ec)) p = p.parent_path();
    for (; !p.empty(); p = p.parent_path()) {
        if (fs::exists(p / ".git", ec) || fs::is_directory(p / "instances" / "suites", ec))
            return p;
        if (p == p.root_path()) break;
    }
    return {};
}

fs::path default_benchmarks_root(const fs::path& near) {
    if (const char* env = std::getenv("HOCBS_BENCHMARKS"); env && *env) return fs::path(env);
    fs::path repo = find_repo_root(near);
    if (repo.empty()) repo = fs::current_path();
    return (repo / ".." / "shared" / "benchmarks").lexically_normal();
}

std::vector<Job> expand_suite(const Suite& suite, const ExpandOptions& opts,
                              std::vector<std::string>* warnings) {
    const std::string& file = suite.file;
    // Variants: through the one table, never a list of our own.
    std::vector<std::string> variants;
    auto known_list = [] {
        std::string out;
        for (const std::string& n : variant_names()) out += (out.empty() ? "" : ", ") + n;
        return out;
    };
    const std::vector<std::string>& wanted =
        opts.variants_override.empty() ? suite.variants : opts.variants_override;
    for (const std::string& v : wanted) {
        if (v == "all") {
            for (const std::string& n : variant_names()) variants.push_back(n);
            continue;
        }
        std::string why;
        const auto config = config_from_name(v, &why);
        if (!config) {
            if (opts.skip_unavailable_variants) {
                if (warnings)
                    warnings->push_back("variant '" + v + "' is not available in this build (" +
                                        why + "): skipped");
                continue;
            }
            suite_error(file, "variants",
                        "variant '" + v + "' is not available in this build: " + why +
                            " (the table: " + known_list() +
                            "; pass --skip-unavailable to run the others)");
        }
        variants.push_back(config->name());
    }
    if (variants.empty())
        suite_error(file, "variants", "no variant of this suite is available in this build");

    const fs::path suite_dir = fs::path(file).parent_path();
    const double time_limit =
        opts.time_limit_override > 0 ? opts.time_limit_override : suite.time_limit_s;
    std::vector<Job> jobs;
    std::size_t instances = 0;
    auto add_jobs = [&](const std::string& map_name, const std::string& scen_shown,
                        const std::string& instance, const fs::path& map_path,
                        const fs::path& scen_path, int k) {
        // With another solver, it goes first on every other instance (side by side,
        // alternating, so that neither always runs on a warmer or busier machine).
        std::vector<std::string> order = variants;
        if (!opts.cbsh2rtc.empty()) {
            if (instances % 2 == 0)
                order.push_back(cbsh2rtc_solver_name());
            else
                order.insert(order.begin(), cbsh2rtc_solver_name());
        }
        ++instances;
        for (const std::string& v : order) {
            Job job;
            job.suite = suite.name;
            job.map_name = map_name;
            job.scen = scen_shown;
            job.instance = instance;
            job.map_path = map_path.string();
            job.scen_path = scen_path.string();
            job.k = k;
            job.solver = v;
            job.time_limit_s = time_limit;
            job.memory_limit_mb = suite.memory_limit_mb;
            job.seed = suite.seed;
            if (v == cbsh2rtc_solver_name() && !opts.cbsh2rtc.empty())
                job.external_bin = opts.cbsh2rtc;
            jobs.push_back(std::move(job));
        }
    };

    for (const SuiteEntry& e : suite.entries) {
        if (!e.generate.empty()) {
            const fs::path dir = opts.work_dir / suite.name;
            std::error_code ec;
            fs::create_directories(dir, ec);
            if (ec)
                suite_error(file, e.where,
                            "cannot create the work folder " + dir.string() + ": " + ec.message());
            const int kmax = *std::max_element(e.agents.begin(), e.agents.end());
            std::vector<std::uint64_t> seeds = e.seeds;
            if (opts.max_instances > 0 && static_cast<int>(seeds.size()) > opts.max_instances)
                seeds.resize(static_cast<std::size_t>(opts.max_instances));
            for (std::uint64_t seed : seeds) {
                json p = e.params;
                p["agents"] = kmax;
                std::string name;
                Instance inst;
                try {
                    inst = generate_instance(e.generate, p, seed, &name);
                } catch (const std::invalid_argument& ex) {
                    suite_error(file, e.where,
                                std::string(ex.what()) + " (seed " + std::to_string(seed) + ")");
                }
                const fs::path map_path = dir / (name + ".map");
                const fs::path scen_path = dir / (name + ".scen");
                write_atomically(inst, map_path, scen_path);
                for (int k : e.agents)
                    add_jobs(e.generate, suite.name + "/" + name + ".scen", name, map_path,
                             scen_path, k);
            }
            continue;
        }
        const fs::path root = e.base == "suite" ? suite_dir : opts.benchmarks_root;
        const std::string hint = e.base == "suite" ? std::string() : missing_data_hint(root);
        if (e.base != "suite" && !fs::is_directory(root))
            suite_error(file, e.where, "the benchmark folder does not exist" + hint);
        const fs::path map_path = root / e.map;
        if (!fs::is_regular_file(map_path))
            suite_error(file, e.where + ".map", "no such file " + map_path.string() + hint);
        const std::string map_name = map_path.stem().string();
        for (int k : e.agents) {
            std::vector<std::string> patterns;
            for (const std::string& pat : e.scen) {
                const std::string with_k = audit::replace_all(pat, "{k}", std::to_string(k));
                if (e.indices.empty()) {
                    patterns.push_back(with_k);
                } else {
                    for (int i : e.indices)
                        patterns.push_back(audit::replace_all(with_k, "{i}", std::to_string(i)));
                }
            }
            std::vector<std::string> files;  // relative to root
            for (const std::string& pat : patterns) {
                const fs::path rel(pat);
                std::vector<std::string> matched;
                if (!has_glob(rel.filename().string())) {
                    if (!fs::is_regular_file(root / rel))
                        suite_error(file, e.where + ".scen",
                                    "no such file " + (root / rel).string() + hint);
                    matched.push_back(rel.string());
                } else {
                    const fs::path dir = root / rel.parent_path();
                    if (!fs::is_directory(dir))
                        suite_error(file, e.where + ".scen",
                                    "no such folder " + dir.string() + hint);
                    const std::string glob = rel.filename().string();
                    for (const auto& de : fs::directory_iterator(dir)) {
                        const std::string fname = de.path().filename().string();
                        if (de.is_regular_file() && fnmatch(glob.c_str(), fname.c_str(), 0) == 0)
                            matched.push_back((rel.parent_path() / fname).string());
                    }
                    std::sort(matched.begin(), matched.end(), natural_less);
                    if (matched.empty())
                        suite_error(file, e.where + ".scen",
                                    "no file matches " + (root / rel).string() + hint);
                }
                if (e.max_files > 0 && static_cast<int>(matched.size()) > e.max_files)
                    matched.resize(static_cast<std::size_t>(e.max_files));
                if (opts.max_instances > 0 && static_cast<int>(matched.size()) > opts.max_instances)
                    matched.resize(static_cast<std::size_t>(opts.max_instances));
                files.insert(files.end(), matched.begin(), matched.end());
            }
            for (const std::string& rel : files) {
                const fs::path scen_path = root / rel;
                const int rows = count_scen_rows(scen_path.string());
                if (rows < k)
                    suite_error(file, e.where,
                                scen_path.string() + " has " + std::to_string(rows) +
                                    " agents, fewer than k = " + std::to_string(k));
                add_jobs(map_name, rel, fs::path(rel).stem().string(), map_path, scen_path, k);
            }
        }
    }
    return jobs;
}

}  // namespace hocbs::bench
