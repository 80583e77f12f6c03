// InputError: "FILE:LINE: message" (or "FILE: message" when the line is 0).
#include "mapfv/input_error.hpp"

#include <utility>

#include "mapfv/cell.hpp"

namespace mapfv {

namespace {
std::string compose(const std::string& file, std::size_t line, const std::string& message) {
    if (line == 0) return file + ": " + message;
    return file + ":" + std::to_string(line) + ": " + message;
}
}  // namespace

InputError::InputError(std::string file, std::size_t line, std::string message)
    : std::runtime_error(compose(file, line, message)),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)) {}

std::string to_string(Cell c) {
    // Appended piece by piece: GCC 12 gives a false -Wrestrict on "(" + to_string() at -O2.
    std::string s = "(";
    s += std::to_string(c.x);
    s += ',';
    s += std::to_string(c.y);
    s += ')';
    return s;
}

}  // namespace mapfv
