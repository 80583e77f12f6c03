// certify(): the checker's steps (docs/certificates.md, "What the checker does"):
// header, instance (blocked set, digests, k), records, the plan of an optimal claim,
// then every tree; the verdict and its JSON form.
#include "mapfv/certify.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "mapfv/certify/sha256.hpp"
#include "mapfv/check.hpp"
#include "mapfv/grid.hpp"
#include "mapfv/plan.hpp"
#include "mapfv/scenario.hpp"
#include "reader.hpp"
#include "verify.hpp"

namespace mapfv::cert {

std::string CertifyResult::summary() const {
    if (verdict == Verdict::rejected) return "rejected: " + flaw.message;
    return optimal ? "verified: optimal SOC " + std::to_string(value)
                   : "verified: SOC >= " + std::to_string(value);
}

CertifyResult certify(std::string_view certificate, const std::string& certificate_name,
                      std::string_view map_text, const std::string& map_name,
                      std::string_view scen_text, const std::string& scen_name, std::size_t k,
                      const CertifyOptions& requested) {
    CertifyOptions options = requested;
    options.max_time = std::clamp<std::int64_t>(options.max_time, 0, std::int64_t{1} << 30);
    CertifyResult result;
    try {
        Header header = read_header(certificate, certificate_name);
        result.optimal = header.optimal;
        result.value = header.claim;
        if (options.blocked && *options.blocked != header.blocked)
            reject(1, "another instance: the certificate's blocked set is \"" + header.blocked +
                          "\", not \"" + *options.blocked + "\"");
        if (static_cast<std::uint64_t>(header.k) != k)
            reject(1, "another instance: the certificate is for k = " + std::to_string(header.k) +
                          " agents, not " + std::to_string(k));
        const std::string map_digest = sha256_hex(map_text);
        if (map_digest != header.map_sha256)
            reject(1, "another instance: the map's SHA-256 is " + map_digest +
                          ", the certificate's is " + header.map_sha256);
        const std::string scen_digest = sha256_hex(scen_text);
        if (scen_digest != header.scen_sha256)
            reject(1, "another instance: the scenario's SHA-256 is " + scen_digest +
                          ", the certificate's is " + header.scen_sha256);
        MapOptions map_options;
        map_options.blocked = header.blocked;
        Grid grid = parse_map(map_text, map_name, map_options);
        const Instance instance = parse_scen(scen_text, scen_name, grid, k);
        if (header.optimal) {
            CheckOptions check;
            check.check_plan_claims = false;
            const Report report = check_plan(instance, header.plan, check);
            if (!report.valid())
                reject(1, "the plan of the optimal claim is invalid: " +
                              report.violations.front().message);
            if (*report.soc != header.claim)
                reject(1, "the plan of the optimal claim has SOC " + std::to_string(*report.soc) +
                              ", not the claimed " + std::to_string(header.claim));
        }
        const Certificate cert =
            read_certificate(certificate, certificate_name, std::move(header), instance, options);
        WorkBudget budget(options.max_work, options.max_work_per_search);
        const std::vector<std::int64_t> bounds =
            verify_trees(instance, cert, options, budget, result.stats);
        const std::int64_t main = bounds[static_cast<std::size_t>(cert.tree_index.at(0))];
        if (main != kInfinite) result.bound = main;
        result.verdict = Verdict::verified;
    } catch (const Rejection& r) {
        result.verdict = Verdict::rejected;
        result.flaw = r.flaw();
    }
    return result;
}

CertifyResult certify_files(const std::filesystem::path& certificate,
                            const std::filesystem::path& map, const std::filesystem::path& scen,
                            std::size_t k, const CertifyOptions& options) {
    const std::string cert_text = read_text_file(certificate, kMaxPlanFileBytes);
    const std::string map_text = read_text_file(map);
    const std::string scen_text = read_text_file(scen);
    return certify(cert_text, certificate.string(), map_text, map.string(), scen_text,
                   scen.string(), k, options);
}

std::string result_to_json(const CertifyResult& r) {
    nlohmann::ordered_json j;
    j["verdict"] = r.verified() ? "verified" : "rejected";
    j["claim"] = r.optimal ? "optimal" : "lower_bound";
    j["value"] = r.value;
    j["bound"] = r.bound ? nlohmann::ordered_json(*r.bound) : nlohmann::ordered_json(nullptr);
    if (r.verified()) {
        j["flaw"] = nullptr;
    } else {
        nlohmann::ordered_json f;
        f["message"] = r.flaw.message;
        f["line"] = r.flaw.line == 0 ? nlohmann::ordered_json(nullptr)
                                     : nlohmann::ordered_json(r.flaw.line);
        f["node"] =
            r.flaw.node ? nlohmann::ordered_json(*r.flaw.node) : nlohmann::ordered_json(nullptr);
        f["tree"] =
            r.flaw.tree ? nlohmann::ordered_json(*r.flaw.tree) : nlohmann::ordered_json(nullptr);
        f["rule"] = r.flaw.rule.empty() ? nlohmann::ordered_json(nullptr)
                                        : nlohmann::ordered_json(r.flaw.rule);
        j["flaw"] = f;
    }
    const CertifyStats& s = r.stats;
    j["stats"] = {{"trees", s.trees},
                  {"nodes", s.nodes},
                  {"frontier", s.frontier},
                  {"cost_searches", s.cost_searches},
                  {"memo_hits", s.memo_hits},
                  {"witness_reuses", s.witness_reuses},
                  {"arrival_searches", s.arrival_searches},
                  {"bfs", s.bfs},
                  {"mdds", s.mdds},
                  {"pair_tests", s.pair_tests},
                  {"pair_memo_hits", s.pair_memo_hits},
                  {"covers", s.covers},
                  {"inexact_covers", s.inexact_covers},
                  {"cover_work", s.cover_work},
                  {"work", s.work}};
    return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

}  // namespace mapfv::cert
