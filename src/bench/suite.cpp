// Suite files: parsing with messages that name the file and the field, and the
// generator specs of their "generate" entries. Their expansion into jobs is in jobs.cpp.
#include "bench/suite.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "gen/generators.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"

namespace hocbs::bench {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* type_name(const json& j) { return j.type_name(); }

std::string get_string(const std::string& file, const std::string& where, const json& j) {
    if (!j.is_string())
        suite_error(file, where, std::string("expected a string, got ") + type_name(j));
    return j.get<std::string>();
}

double get_positive_number(const std::string& file, const std::string& where, const json& j) {
    if (!j.is_number() || j.get<double>() <= 0)
        suite_error(file, where, "expected a positive number, got " + j.dump());
    return j.get<double>();
}

long long get_int(const std::string& file, const std::string& where, const json& j, long long min) {
    if (!j.is_number_integer() || j.get<long long>() < min)
        suite_error(file, where,
                    "expected an integer >= " + std::to_string(min) + ", got " + j.dump());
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
        suite_error(file, where,
                    "expected a string or a non-empty list of strings, got " + j.dump());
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
                suite_error(file, where,
                            "unknown field '" + key + "' (a range has from, to, step)");
        }
        if (!j.contains("from") || !j.contains("to"))
            suite_error(file, where, "a range needs \"from\" and \"to\"");
        const long long from = get_int(file, where + ".from", j["from"], min);
        const long long to = get_int(file, where + ".to", j["to"], from);
        const long long step =
            j.contains("step") ? get_int(file, where + ".step", j["step"], 1) : 1;
        if ((to - from) / step > 1000000) suite_error(file, where, "range too large");
        for (long long v = from; v <= to; v += step) out.push_back(v);
    } else {
        suite_error(
            file, where,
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
            suite_error(file, where, "unknown field '" + key + "' (known: " + list + ")");
        }
    }
}

}  // namespace

void suite_error(const std::string& file, const std::string& where, const std::string& msg) {
    throw InputError(file, 0, where + ": " + msg);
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
        suite_error(file, "suite", std::string("expected a JSON object, got ") + type_name(j));
    check_fields(file, "suite", j,
                 {"name", "description", "notes", "variants", "time_limit_s", "memory_limit_mb",
                  "seed", "instances"});
    Suite s;
    s.file = file;
    if (!j.contains("name")) suite_error(file, "suite", "missing field \"name\"");
    s.name = get_string(file, "name", j["name"]);
    if (s.name.empty() || s.name.find_first_of("/\\|,\" ") != std::string::npos)
        suite_error(file, "name", "must be non-empty without '/', '|', ',', quotes or spaces");
    if (j.contains("description"))
        s.description = get_string(file, "description", j["description"]);
    if (!j.contains("variants")) suite_error(file, "suite", "missing field \"variants\"");
    s.variants = get_strings(file, "variants", j["variants"]);
    if (j.contains("time_limit_s"))
        s.time_limit_s = get_positive_number(file, "time_limit_s", j["time_limit_s"]);
    if (j.contains("memory_limit_mb"))
        s.memory_limit_mb = get_int(file, "memory_limit_mb", j["memory_limit_mb"], 1);
    if (j.contains("seed"))
        s.seed = static_cast<std::uint64_t>(get_int(file, "seed", j["seed"], 0));
    if (!j.contains("instances") || !j["instances"].is_array() || j["instances"].empty())
        suite_error(file, "instances", "expected a non-empty list of instance entries");
    const json& list = j["instances"];
    for (std::size_t n = 0; n < list.size(); ++n) {
        const json& e = list[n];
        SuiteEntry entry;
        entry.where = "instances[" + std::to_string(n) + "]";
        const std::string& w = entry.where;
        if (!e.is_object())
            suite_error(file, w, std::string("expected an object, got ") + type_name(e));
        if (!e.contains("agents")) suite_error(file, w, "missing field \"agents\"");
        for (long long k : get_int_list(file, w + ".agents", e["agents"], 1))
            entry.agents.push_back(static_cast<int>(k));
        if (e.contains("generate")) {
            check_fields(file, w, e, {"generate", "params", "seeds", "agents"});
            entry.generate = get_string(file, w + ".generate", e["generate"]);
            if (e.contains("params")) {
                if (!e["params"].is_object())
                    suite_error(file, w + ".params", "expected an object");
                entry.params = e["params"];
                if (entry.params.contains("agents"))
                    suite_error(file, w + ".params.agents",
                                "set the agent counts in \"agents\", not in params");
            }
            if (!e.contains("seeds")) suite_error(file, w, "missing field \"seeds\"");
            for (long long seed : get_int_list(file, w + ".seeds", e["seeds"], 0))
                entry.seeds.push_back(static_cast<std::uint64_t>(seed));
            // Check the generator and its parameters now, not after hours of runs.
            nlohmann::json p = entry.params;
            p["agents"] = 1;
            try {
                generate_instance(entry.generate, p, 0);
            } catch (const std::invalid_argument& ex) {
                suite_error(file, w, ex.what());
            }
        } else {
            check_fields(file, w, e, {"map", "scen", "agents", "base", "indices", "max_files"});
            if (!e.contains("map")) suite_error(file, w, "missing field \"map\" (or \"generate\")");
            entry.map = get_string(file, w + ".map", e["map"]);
            if (!e.contains("scen")) suite_error(file, w, "missing field \"scen\"");
            entry.scen = get_strings(file, w + ".scen", e["scen"]);
            if (e.contains("base")) {
                entry.base = get_string(file, w + ".base", e["base"]);
                if (entry.base != "benchmarks" && entry.base != "suite")
                    suite_error(file, w + ".base",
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
                suite_error(file, w,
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

}  // namespace hocbs::bench
