// The one error type of mapfv: bad input, with the file and line it came from.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace mapfv {

/// Thrown by every reader when a file (or text) cannot be read or is malformed.
/// what() is "FILE:LINE: message", or "FILE: message" when line() is 0 (the error
/// concerns the whole file, e.g. it cannot be opened or a row is missing).
class InputError : public std::runtime_error {
  public:
    InputError(std::string file, std::size_t line, std::string message);

    const std::string& file() const noexcept { return file_; }
    std::size_t line() const noexcept { return line_; }  ///< 1-based; 0 = not applicable
    const std::string& message() const noexcept { return message_; }

  private:
    std::string file_;
    std::size_t line_;
    std::string message_;
};

}  // namespace mapfv
