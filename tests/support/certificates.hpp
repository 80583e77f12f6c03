// Certificates in tests and fuzzers: one of a hocbs solve on an instance built in
// memory, checked by mapf-certify's library; and mutations of a certificate (one
// constraint changed, a child dropped, a rule swapped, a bound raised, the claim
// changed) for the checker's teeth. A mutant that verifies must still state something
// true (the oracle decides): that is the soundness property.
#pragma once

#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <mapfv/certify.hpp>
#include <nlohmann/json.hpp>

#include "audit/tiny_generators.hpp"
#include "cbs/search.hpp"
#include "ct/proof_log.hpp"

namespace hocbs::test {

struct Certified {
    Result result;
    std::string certificate;  // "" when the result has none (infeasible, memory limit)
    std::string map, scen;    // the instance as files
};

// Solves `inst` with `variant` and proof logging; the certificate names the instance's
// map and scenario texts (audit::map_text, audit::scen_text).
inline Certified certified_solve(const Instance& inst, const std::string& variant, Limits limits) {
    Certified c;
    c.map = audit::map_text(inst);
    c.scen = audit::scen_text(inst, "instance.map");
    ProofLog log(inst, "@OTW");
    log.set_input_texts("instance.map", c.map, "instance.scen", c.scen);
    limits.proof = &log;
    c.result = solve(inst, *config_from_name(variant), limits);
    if (c.result.proof_tree != ProofLog::kMainTree) return c;
    if (c.result.status == SolveStatus::kOptimal)
        log.claim_optimal(c.result.soc, c.result.plan);
    else if (c.result.status == SolveStatus::kTimeout || c.result.status == SolveStatus::kNodeLimit)
        log.claim_lower_bound(c.result.lower_bound);
    else
        return c;
    std::ostringstream out;
    log.write(out, "hocbs " + variant);
    c.certificate = out.str();
    return c;
}

inline mapfv::cert::CertifyResult check_certificate(const Certified& c,
                                                    const std::string& certificate, std::size_t k) {
    return mapfv::cert::certify(certificate, "certificate", c.map, "instance.map", c.scen,
                                "instance.scen", k);
}

enum class Mutation { kConstraint, kDropChild, kSwapRule, kRaiseBound, kClaim };
inline const char* to_string(Mutation m) {
    switch (m) {
        case Mutation::kConstraint:
            return "constraint";
        case Mutation::kDropChild:
            return "drop-child";
        case Mutation::kSwapRule:
            return "swap-rule";
        case Mutation::kRaiseBound:
            return "raise-bound";
        case Mutation::kClaim:
            return "claim";
    }
    return "?";
}

// The mutant of `certificate` (JSON Lines) by `kind`, choosing where with pick(n) in
// [0, n); nullopt when the certificate has nothing to mutate that way. The end
// record's count is kept right, so that the mutant fails (or not) on its meaning.
inline std::optional<std::string> mutate(const std::string& certificate, Mutation kind,
                                         const std::function<std::size_t(std::size_t)>& pick) {
    using json = nlohmann::ordered_json;
    std::vector<json> records;
    std::istringstream in(certificate);
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) records.push_back(json::parse(line));
    if (records.size() < 3) return std::nullopt;
    json& header = records.front();
    auto nodes_with = [&](const std::function<bool(const json&)>& keep) {
        std::vector<std::size_t> out;
        for (std::size_t i = 1; i + 1 < records.size(); ++i)
            if (records[i].contains("node") && keep(records[i])) out.push_back(i);
        return out;
    };
    switch (kind) {
        case Mutation::kConstraint: {
            const auto with = nodes_with([](const json& r) { return !r["add"].empty(); });
            if (with.empty()) return std::nullopt;
            json& add = records[with[pick(with.size())]]["add"];
            json& c = add[pick(add.size())];
            // Shift a time by one (or the agent to another one of the tree's, when the
            // constraint has no time to shift below 0).
            const std::string k = c[0];
            const std::size_t time_at = k == "length_max" || k == "length_min" ? 2
                                        : k == "vertex"                        ? 3
                                        : k == "range"                         ? 3
                                                                               : 4;
            long long t = c[time_at].get<long long>();
            c[time_at] = pick(2) == 0 || t == 0 ? t + 1 : t - 1;
            break;
        }
        case Mutation::kDropChild: {
            const auto split = nodes_with([](const json& r) { return r.contains("split"); });
            if (split.empty()) return std::nullopt;
            json& children = records[split[pick(split.size())]]["split"]["children"];
            const std::size_t which = pick(children.size());
            const long long dropped = children[which];
            children.erase(which);
            // The dropped child and everything below it.
            std::vector<long long> gone{dropped};
            std::vector<json> kept;
            for (json& r : records) {
                if (r.contains("node") && !r["parent"].is_null()) {
                    const long long parent = r["parent"];
                    if (std::find(gone.begin(), gone.end(), parent) != gone.end() ||
                        r["node"].get<long long>() == dropped) {
                        gone.push_back(r["node"].get<long long>());
                        continue;
                    }
                }
                kept.push_back(std::move(r));
            }
            records = std::move(kept);
            break;
        }
        case Mutation::kSwapRule: {
            const auto split = nodes_with([](const json& r) { return r.contains("split"); });
            if (split.empty()) return std::nullopt;
            static const char* rules[] = {"cbs_vertex",
                                          "cbs_edge",
                                          "semi_head_on_edge",
                                          "head_on_edge",
                                          "semi_head_on_vertex",
                                          "head_on_vertex",
                                          "target",
                                          "corridor",
                                          "pseudo_corridor",
                                          "target_corridor",
                                          "rectangle"};
            json& rule = records[split[pick(split.size())]]["split"]["rule"];
            const std::string old = rule;
            std::string now = old;
            while (now == old) now = rules[pick(sizeof rules / sizeof rules[0])];
            rule = now;
            break;
        }
        case Mutation::kRaiseBound: {
            const auto with = nodes_with([](const json& r) { return r.contains("bound"); });
            if (with.empty()) return std::nullopt;
            json& b = records[with[pick(with.size())]]["bound"];
            b = b.get<long long>() + 1;
            break;
        }
        case Mutation::kClaim: {
            json& claim = header["claim"];
            const bool optimal = claim["kind"] == "optimal";
            const long long value = claim[optimal ? "soc" : "bound"];
            const long long changed = pick(2) == 0 || value == 0 ? value + 1 : value - 1;
            claim[optimal ? "soc" : "bound"] = changed;
            for (json& r : records)
                if (r.contains("tree") && !r.contains("node") && r["tree"] == 0)
                    r["claim"] = changed;
            break;
        }
    }
    records.back() = json{{"end", {{"records", records.size() - 2}}}};
    std::string out;
    for (const json& r : records) out += r.dump() + "\n";
    return out;
}

// Whether the statement of a certificate is true, given the instance's true optimum
// (nullopt: the instance has no solution).
inline bool claim_is_true(const std::string& certificate, std::optional<long long> optimum) {
    const auto header = nlohmann::json::parse(certificate.substr(0, certificate.find('\n')));
    const auto& claim = header["claim"];
    if (claim["kind"] == "optimal") return optimum && claim["soc"].get<long long>() == *optimum;
    return !optimum || claim["bound"].get<long long>() <= *optimum;
}

}  // namespace hocbs::test
