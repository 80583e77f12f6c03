// Auditing an optimality claim (`hocbs audit claim`): is this plan, of this cost, an
// optimal solution of this instance? The plan is checked by the independent validator;
// the optimum is computed with the strongest hocbs variant and, when the instance is
// small enough, also with the exact oracle (the two must agree).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <mapfv/check.hpp>
#include <mapfv/oracle.hpp>
#include <mapfv/plan.hpp>

#include "cbs/search.hpp"
#include "core/instance.hpp"

namespace hocbs::audit {

enum class ClaimVerdict : std::uint8_t {
    kConfirmed,     // the plan is valid and its SOC is the optimum
    kRefuted,       // the plan is valid but a cheaper plan exists (the witness)
    kUndecided,     // limits reached: the optimum lies in [lower_bound, plan SOC)
    kInvalid,       // the validator rejects the plan or its claimed cost
    kInconsistent,  // hocbs and the oracle disagree, or contradict a valid plan: a bug
};
// "confirmed", "refuted", "undecided", "invalid", "inconsistent".
const char* to_string(ClaimVerdict verdict);

struct ClaimOptions {
    std::optional<std::int64_t> claimed_soc;  // default: the plan's own SOC
    std::string variant;                      // default: default_variant()
    Limits limits;                            // for the hocbs search
    bool use_oracle = true;                   // when the instance is small enough
    mapfv::OracleOptions oracle;
};

struct ClaimResult {
    ClaimVerdict verdict = ClaimVerdict::kUndecided;
    std::string message;   // one line
    mapfv::Report report;  // the validator's report on the plan
    std::optional<std::int64_t> plan_soc;
    std::optional<std::int64_t> claimed_soc;
    std::optional<std::int64_t> optimum;  // when known
    long long lower_bound = 0;            // the best proven lower bound
    std::string decided_by;               // "WDG+h", "oracle", "WDG+h and oracle", ...
    std::optional<mapfv::Plan> witness;   // kRefuted: an optimal plan, cheaper than the claim
    Result search;                        // the hocbs run (status kTimeout if not run)
    bool searched = false;
    mapfv::OracleResult oracle;
    bool oracle_run = false;
};

// Requires a well-formed instance; throws std::invalid_argument for an unknown variant.
ClaimResult audit_claim(const Instance& instance, const mapfv::Plan& plan,
                        const ClaimOptions& options = {});

}  // namespace hocbs::audit
