// Suite files: parsing with messages that name the file and the field, and expansion
// into jobs (glob matching, {k}/{i} substitution, generated instances).
#include "bench/suite.hpp"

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
#include "gen/generators.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"

namespace hocbs::bench {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* type_name(const json& j) { return j.type_name(); }

[[noreturn]] void fail(const std::string& file, const std::string& where, const std::string& msg) {
    throw InputError(file, 0, where + ": " + msg);
}

std::string get_string(const std::string& file, const std::string& where, const json& j) {
    if (!j.is_string()) fail(file, where, std::string("expected a string, got ") + type_name(j));
    return j.get<std::string>();
}

double get_positive_number(const std::string& file, const std::string& where, const json& j) {
    if (!j.is_number() || j.get<double>() <= 0)
        fail(file, where, "expected a positive number, got " + j.dump());
    return j.get<double>();
}

long long get_int(const std::string& file, const std::string& where, const json& j, long long min) {
    if (!j.is_number_integer() || j.get<long long>() < min)
        fail(file, where, "expected an integer >= " + std::to_string(min) + ", got " + j.dump());
    return j.get<long long>();
}

std::vector<std::string> get_strings(const std::string& file, const std::string& where,
                                     const json& j) {
    std::vector<std::string> out;
    if (j.is_string()) {
        out.push_back(j.get<std::string>());
    } else if (j.is_array() && !j.empty()) {
        for (std::size_t i = 0; i < j.size(); ++i)
            out.push_back(get_string(file, where + "[" + std::to_string(i) + "]", j[i]));
    } else {
        fail(file, where, "expected a string or a non-empty list of strings, got " + j.dump());
    }
    return out;
}

// A list of integers >= min, or {"from": a, "to": b} (inclusive), optionally "step".
std::vector<long long> get_int_list(const std::string& file, const std::string& where,
                                    const json& j, long long min) {
    std::vector<long long> out;
    if (j.is_array() && !j.empty()) {
        for (std::size_t i = 0; i < j.size(); ++i)
            out.push_back(get_int(file, where + "[" + std::to_string(i) + "]", j[i], min));
    } else if (j.is_object()) {
        for (const auto& [key, value] : j.items()) {
            if (key != "from" && key != "to" && key != "step")
                fail(file, where, "unknown field '" + key + "' (a range has from, to, step)");
        }
        if (!j.contains("from") || !j.contains("to"))
            fail(file, where, "a range needs \"from\" and \"to\"");
        const long long from = get_int(file, where + ".from", j["from"], min);
        const long long to = get_int(file, where + ".to", j["to"], from);
        const long long step =
            j.contains("step") ? get_int(file, where + ".step", j["step"], 1) : 1;
        if ((to - from) / step > 1000000) fail(file, where, "range too large");
        for (long long v = from; v <= to; v += step) out.push_back(v);
    } else {
        fail(file, where,
             "expected a non-empty list of integers or {\"from\": a, \"to\": b}, got " + j.dump());
    }
    return out;
}

void check_fields(const std::string& file, const std::string& where, const json& j,
                  const std::set<std::string>& known) {
    for (const auto& [key, value] : j.items()) {
        if (!known.count(key)) {
            std::string list;
            for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
            fail(file, where, "unknown field '" + key + "' (known: " + list + ")");
        }
    }
}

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

Suite parse_suite(const std::string& text, const std::string& file) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        int line = 1;
        for (std::size_t i = 0; i < std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
             ++i)
            if (text[i] == '\n') ++line;
        std::string msg = e.what();
        const auto close = msg.find("] ");
        if (close != std::string::npos) msg = msg.substr(close + 2);
        throw InputError(file, line, "invalid JSON: " + msg);
    }
    if (!j.is_object())
        fail(file, "suite", std::string("expected a JSON object, got ") + type_name(j));
    check_fields(file, "suite", j,
                 {"name", "description", "notes", "variants", "time_limit_s", "memory_limit_mb",
                  "seed", "instances"});
    Suite s;
    s.file = file;
    if (!j.contains("name")) fail(file, "suite", "missing field \"name\"");
    s.name = get_string(file, "name", j["name"]);
    if (s.name.empty() || s.name.find_first_of("/\\|,\" ") != std::string::npos)
        fail(file, "name", "must be non-empty without '/', '|', ',', quotes or spaces");
    if (j.contains("description"))
        s.description = get_string(file, "description", j["description"]);
    if (!j.contains("variants")) fail(file, "suite", "missing field \"variants\"");
    s.variants = get_strings(file, "variants", j["variants"]);
    if (j.contains("time_limit_s"))
        s.time_limit_s = get_positive_number(file, "time_limit_s", j["time_limit_s"]);
    if (j.contains("memory_limit_mb"))
        s.memory_limit_mb = get_int(file, "memory_limit_mb", j["memory_limit_mb"], 1);
    if (j.contains("seed"))
        s.seed = static_cast<std::uint64_t>(get_int(file, "seed", j["seed"], 0));
    if (!j.contains("instances") || !j["instances"].is_array() || j["instances"].empty())
        fail(file, "instances", "expected a non-empty list of instance entries");
    const json& list = j["instances"];
    for (std::size_t n = 0; n < list.size(); ++n) {
        const json& e = list[n];
        SuiteEntry entry;
        entry.where = "instances[" + std::to_string(n) + "]";
        const std::string& w = entry.where;
        if (!e.is_object()) fail(file, w, std::string("expected an object, got ") + type_name(e));
        if (!e.contains("agents")) fail(file, w, "missing field \"agents\"");
        for (long long k : get_int_list(file, w + ".agents", e["agents"], 1))
            entry.agents.push_back(static_cast<int>(k));
        if (e.contains("generate")) {
            check_fields(file, w, e, {"generate", "params", "seeds", "agents"});
            entry.generate = get_string(file, w + ".generate", e["generate"]);
            if (e.contains("params")) {
                if (!e["params"].is_object()) fail(file, w + ".params", "expected an object");
                entry.params = e["params"];
                if (entry.params.contains("agents"))
                    fail(file, w + ".params.agents",
                         "set the agent counts in \"agents\", not in params");
            }
            if (!e.contains("seeds")) fail(file, w, "missing field \"seeds\"");
            for (long long seed : get_int_list(file, w + ".seeds", e["seeds"], 0))
                entry.seeds.push_back(static_cast<std::uint64_t>(seed));
            // Check the generator and its parameters now, not after hours of runs.
            nlohmann::json p = entry.params;
            p["agents"] = 1;
            try {
                generate_instance(entry.generate, p, 0);
            } catch (const std::invalid_argument& ex) {
                fail(file, w, ex.what());
            }
        } else {
            check_fields(file, w, e, {"map", "scen", "agents", "base", "indices", "max_files"});
            if (!e.contains("map")) fail(file, w, "missing field \"map\" (or \"generate\")");
            entry.map = get_string(file, w + ".map", e["map"]);
            if (!e.contains("scen")) fail(file, w, "missing field \"scen\"");
            entry.scen = get_strings(file, w + ".scen", e["scen"]);
            if (e.contains("base")) {
                entry.base = get_string(file, w + ".base", e["base"]);
                if (entry.base != "benchmarks" && entry.base != "suite")
                    fail(file, w + ".base",
                         "expected \"benchmarks\" or \"suite\", got \"" + entry.base + "\"");
            }
            if (e.contains("indices")) {
                for (long long i : get_int_list(file, w + ".indices", e["indices"], 0))
                    entry.indices.push_back(static_cast<int>(i));
            }
            const bool uses_i = std::any_of(
                entry.scen.begin(), entry.scen.end(),
                [](const std::string& p) { return p.find("{i}") != std::string::npos; });
            if (uses_i != !entry.indices.empty())
                fail(file, w,
                     uses_i ? "\"scen\" uses {i} but there are no \"indices\""
                            : "\"indices\" given but \"scen\" has no {i}");
            if (e.contains("max_files"))
                entry.max_files =
                    static_cast<int>(get_int(file, w + ".max_files", e["max_files"], 1));
        }
        s.entries.push_back(std::move(entry));
    }
    return s;
}

Suite read_suite(const std::string& path) { return parse_suite(read_file(path), path); }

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

Instance generate_instance(const std::string& kind, const json& params, std::uint64_t seed,
                           std::string* name) {
    auto check_keys = [&](const std::set<std::string>& known) {
        for (const auto& [key, value] : params.items()) {
            if (!known.count(key)) {
                std::string list;
                for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
                throw std::invalid_argument(kind + ": unknown parameter '" + key +
                                            "' (known: " + list + ")");
            }
        }
    };
    auto int_param = [&](int& field, const char* key) {
        if (!params.contains(key)) return;
        const json& v = params[key];
        if (!v.is_number_integer())
            throw std::invalid_argument(kind + ": " + key + ": expected an integer, got " +
                                        v.dump());
        field = v.get<int>();
    };
    if (kind == "random") {
        check_keys({"width", "height", "obstacles", "agents"});
        gen::RandomGridParams p;
        int_param(p.width, "width");
        int_param(p.height, "height");
        int_param(p.agents, "agents");
        if (params.contains("obstacles")) {
            if (!params["obstacles"].is_number())
                throw std::invalid_argument("random: obstacles: expected a number, got " +
                                            params["obstacles"].dump());
            p.obstacles = params["obstacles"].get<double>();
        }
        if (name) *name = gen::instance_name(p, seed);
        return gen::generate_random(p, seed);
    }
    if (kind == "empty") {
        check_keys({"width", "height", "agents"});
        gen::EmptyGridParams p;
        int_param(p.width, "width");
        int_param(p.height, "height");
        int_param(p.agents, "agents");
        if (name) *name = gen::instance_name(p, seed);
        return gen::generate_empty(p, seed);
    }
    if (kind == "warehouse") {
        check_keys({"side_columns", "shelf_columns", "shelf_rows", "shelf_length", "shelf_depth",
                    "aisle", "agents"});
        gen::WarehouseParams p;
        int_param(p.side_columns, "side_columns");
        int_param(p.shelf_columns, "shelf_columns");
        int_param(p.shelf_rows, "shelf_rows");
        int_param(p.shelf_length, "shelf_length");
        int_param(p.shelf_depth, "shelf_depth");
        int_param(p.aisle, "aisle");
        int_param(p.agents, "agents");
        if (name) *name = gen::instance_name(p, seed);
        return gen::generate_warehouse(p, seed);
    }
    if (kind == "corridor") {
        check_keys({"length", "pocket_every", "pocket_depth", "end_zone", "agents"});
        gen::CorridorParams p;
        int_param(p.length, "length");
        int_param(p.pocket_every, "pocket_every");
        int_param(p.pocket_depth, "pocket_depth");
        int_param(p.end_zone, "end_zone");
        int_param(p.agents, "agents");
        if (name) *name = gen::instance_name(p, seed);
        return gen::generate_corridor(p, seed);
    }
    throw std::invalid_argument("unknown generator '" + kind +
                                "' (known: random, empty, warehouse, corridor)");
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
            fail(file, "variants",
                 "variant '" + v + "' is not available in this build: " + why + " (the table: " +
                     known_list() + "; pass --skip-unavailable to run the others)");
        }
        variants.push_back(config->name());
    }
    if (variants.empty())
        fail(file, "variants", "no variant of this suite is available in this build");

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
                fail(file, e.where,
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
                    fail(file, e.where,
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
            fail(file, e.where, "the benchmark folder does not exist" + hint);
        const fs::path map_path = root / e.map;
        if (!fs::is_regular_file(map_path))
            fail(file, e.where + ".map", "no such file " + map_path.string() + hint);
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
                        fail(file, e.where + ".scen",
                             "no such file " + (root / rel).string() + hint);
                    matched.push_back(rel.string());
                } else {
                    const fs::path dir = root / rel.parent_path();
                    if (!fs::is_directory(dir))
                        fail(file, e.where + ".scen", "no such folder " + dir.string() + hint);
                    const std::string glob = rel.filename().string();
                    for (const auto& de : fs::directory_iterator(dir)) {
                        const std::string fname = de.path().filename().string();
                        if (de.is_regular_file() && fnmatch(glob.c_str(), fname.c_str(), 0) == 0)
                            matched.push_back((rel.parent_path() / fname).string());
                    }
                    std::sort(matched.begin(), matched.end(), natural_less);
                    if (matched.empty())
                        fail(file, e.where + ".scen",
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
                    fail(file, e.where,
                         scen_path.string() + " has " + std::to_string(rows) +
                             " agents, fewer than k = " + std::to_string(k));
                add_jobs(map_name, rel, fs::path(rel).stem().string(), map_path, scen_path, k);
            }
        }
    }
    return jobs;
}

}  // namespace hocbs::bench
