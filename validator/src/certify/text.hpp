// What the certificate checks share: how a cell and a time are written in messages,
// and addition on times where kInfinite stands for infinity. Internal to mapfv.
#pragma once

#include <cstdint>
#include <string>

#include "mapfv/cell.hpp"
#include "mapfv/certify/constraint.hpp"

namespace mapfv::cert {

/// "[x, y]", as cells are written in a certificate.
inline std::string cell_text(Cell c) {
    return "[" + std::to_string(c.x) + ", " + std::to_string(c.y) + "]";
}

/// A time or a bound, "infinity" for kInfinite.
inline std::string time_text(std::int64_t t) {
    return t == kInfinite ? std::string("infinity") : std::to_string(t);
}

/// Saturating addition: kInfinite plus anything is kInfinite.
inline std::int64_t plus(std::int64_t a, std::int64_t b) {
    return a == kInfinite || b == kInfinite ? kInfinite : a + b;
}

}  // namespace mapfv::cert
