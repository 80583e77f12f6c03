// mapf-certify's library part: checks a hocbs certificate (docs/certificates.md) - a
// constraint tree whose frontier bounds the optimal sum of costs - against a MovingAI
// instance, computing every number it relies on itself (digests, constrained costs,
// earliest arrivals, BFS distances, MDDs, vertex covers) and trusting none written in
// the file. Shares no code with the solver in src/.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mapfv::cert {

struct CertifyOptions {
    /// Largest time a constraint, binding or length bound may name; a certificate
    /// asking for later ones is refused (rejected with a message saying so). At most
    /// 2^30.
    std::int64_t max_time = 1'000'000;
    /// Work units (expanded search states, MDD and joint states) for the whole check,
    /// and for one search, MDD or pair test; past them the certificate is refused.
    /// A search keeps about 60 bytes per state it generates: the per-search limit
    /// also bounds its memory (10^7 units: well under 2 GB).
    std::uint64_t max_work = 20'000'000'000ULL;
    std::uint64_t max_work_per_search = 10'000'000ULL;
    /// Work (branch-and-bound nodes times component size) per connected component of
    /// a vertex cover; past it the component counts with a lower bound (never more
    /// than its true value).
    std::uint64_t max_cover_work = 200'000'000;
    /// If set, the header's blocked set must be exactly this (another instance otherwise).
    std::optional<std::string> blocked;
    /// Memory for cached BFS distance arrays, in cells (about 4 bytes each).
    std::size_t distance_cache_cells = std::size_t{1} << 25;
};

/// The first flaw found. `message` is complete ("node 7 (tree 0, line 12, rule
/// corridor): ..."); the other fields repeat what it names, when known.
struct Flaw {
    std::string message;
    std::size_t line = 0;  ///< 1-based line of the certificate, 0 if none
    std::optional<std::int64_t> node;
    std::optional<std::int64_t> tree;
    std::string rule;  ///< "" if none
};

struct CertifyStats {
    std::uint64_t trees = 0, nodes = 0, frontier = 0;
    std::uint64_t cost_searches = 0;  ///< optimal-cost searches run
    std::uint64_t memo_hits = 0;      ///< costs found in the memo of (agent, constraints)
    std::uint64_t witness_reuses =
        0;  ///< costs kept because the old path obeys the new constraints
    std::uint64_t arrival_searches = 0;  ///< earliest-arrival searches
    std::uint64_t bfs = 0;               ///< BFS distance arrays computed
    std::uint64_t mdds = 0, pair_tests = 0, pair_memo_hits = 0;
    std::uint64_t covers = 0, inexact_covers = 0, cover_work = 0;
    std::uint64_t work = 0;  ///< work units used
};

enum class Verdict { verified, rejected };

struct CertifyResult {
    Verdict verdict = Verdict::rejected;
    bool optimal = false;    ///< the claim: optimal (SOC = value) or lower bound (SOC >= value)
    std::int64_t value = 0;  ///< the claimed N or L
    std::optional<std::int64_t>
        bound;  ///< the main tree's verified bound (nullopt: infinite or not reached)
    Flaw flaw;  ///< when rejected
    CertifyStats stats;

    bool verified() const noexcept { return verdict == Verdict::verified; }
    /// "verified: optimal SOC N", "verified: SOC >= L" or "rejected: <flaw>".
    std::string summary() const;
};

/// Checks certificate text against the map and scenario given as their bytes (the
/// digests are of exactly these bytes) with the first k scenario rows as agents.
/// The map is read with the blocked set of the certificate's header.
/// Throws InputError (file = the *_name given, line = the certificate's line) for
/// unreadable input: a certificate line that is not JSON (or empty, or with a CR or
/// a BOM), a malformed map or scenario. Every other flaw is a `rejected` result; the
/// work is bounded by the options. Deterministic.
CertifyResult certify(std::string_view certificate, const std::string& certificate_name,
                      std::string_view map_text, const std::string& map_name,
                      std::string_view scen_text, const std::string& scen_name, std::size_t k,
                      const CertifyOptions& options = {});

/// certify() on files (read as streams; InputError if one cannot be read).
CertifyResult certify_files(const std::filesystem::path& certificate,
                            const std::filesystem::path& map, const std::filesystem::path& scen,
                            std::size_t k, const CertifyOptions& options = {});

/// The names of the split rules the checker knows (docs/certificates.md, "Split
/// rules"); a certificate using any other rule is rejected.
std::vector<std::string> known_rules();

/// The result as one JSON object: {"verdict", "claim", "value", "bound", "flaw":
/// {"message", "line", "node", "tree", "rule"}, "stats": {...}}.
std::string result_to_json(const CertifyResult& result);

}  // namespace mapfv::cert
