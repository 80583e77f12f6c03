// Test helper: every solved plan goes through the independent validator (mapfv),
// through the one bridge in src/audit/validation.hpp.
#pragma once

#include "audit/validation.hpp"

namespace hocbs::test {

using hocbs::first_violation;
using hocbs::to_mapfv;
inline mapfv::Report validate(const Instance& inst, const Result& result) {
    return validate_result(inst, result);
}

}  // namespace hocbs::test
