// The one error type for bad input: it names the file and the line (1-based; 0 when
// the problem is not on one line, e.g. a file that cannot be opened).
#pragma once

#include <stdexcept>
#include <string>

namespace hocbs {

class InputError : public std::runtime_error {
  public:
    InputError(std::string file, int line, std::string message);

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& message() const { return message_; }

  private:
    std::string file_;
    int line_;
    std::string message_;
};

}  // namespace hocbs
