// Shared helpers of the fuzz harnesses: the property check that aborts (so libFuzzer
// saves the input and the replay ctest fails), a reader that turns fuzz bytes into
// bounded numbers, and small text utilities. Header-only, no dependency on src/ or
// validator/ so that every harness can use it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

// Declared here so that the replay driver and the harnesses agree on it.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace hocbs::fuzz {

// A property failed: print what and where, then abort (a "crash" for libFuzzer).
[[noreturn]] inline void property_failed(const char* expr, const std::string& detail,
                                         const char* file, int line) {
    std::fprintf(stderr, "\n*** fuzz property failed: %s\n*** at %s:%d\n*** %s\n", expr, file, line,
                 detail.c_str());
    std::fflush(stderr);
    std::abort();
}

// FUZZ_CHECK(condition, detail-string-expression): the property every harness asserts.
#define FUZZ_CHECK(cond, detail)                                                          \
    do {                                                                                  \
        if (!(cond)) ::hocbs::fuzz::property_failed(#cond, (detail), __FILE__, __LINE__); \
    } while (false)

// Consumes fuzz bytes from the front; past the end every read returns 0, so any input
// decodes to something.
class Bytes {
  public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
    // Uniform-ish in [lo, hi] (hi - lo < 2^16).
    int in_range(int lo, int hi) {
        const unsigned span = static_cast<unsigned>(hi - lo) + 1;
        unsigned v = byte();
        if (span > 256) v = (v << 8) | byte();
        return lo + static_cast<int>(v % span);
    }
    bool flag() { return (byte() & 1) != 0; }
    std::uint64_t u64() {
        std::uint64_t v = 0;
        for (int i = 0; i < 8; ++i) v = (v << 8) | byte();
        return v;
    }
    bool empty() const { return pos_ >= size_; }
    std::size_t remaining() const { return pos_ < size_ ? size_ - pos_ : 0; }
    // The rest of the input as text.
    std::string_view rest() const {
        return {reinterpret_cast<const char*>(data_) + (pos_ < size_ ? pos_ : size_), remaining()};
    }

  private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

// Number of lines of text as both readers count them (a final line break does not
// start an extra line); error lines may be at most one past it (the end of the file).
inline std::size_t count_lines(std::string_view text) {
    std::size_t n = 0, begin = 0;
    while (begin < text.size()) {
        const std::size_t end = text.find('\n', begin);
        ++n;
        if (end == std::string_view::npos) break;
        begin = end + 1;
    }
    return n;
}

// The typed-error contract of both readers: what() is "FILE:LINE: message" (LINE > 0)
// or "FILE: message" (LINE == 0), with a non-empty message and LINE within the text.
template <class Error>
void check_input_error(const Error& e, std::string_view text, const std::string& file) {
    const std::size_t line = static_cast<std::size_t>(e.line());
    FUZZ_CHECK(!e.message().empty(), std::string("empty message: ") + e.what());
    FUZZ_CHECK(e.file() == file, std::string("wrong file in: ") + e.what());
    FUZZ_CHECK(line <= count_lines(text) + 1, std::string("line past the end (") +
                                                  std::to_string(count_lines(text)) +
                                                  " lines): " + e.what());
    const std::string expected = line > 0 ? file + ":" + std::to_string(line) + ": " + e.message()
                                          : file + ": " + e.message();
    FUZZ_CHECK(expected == e.what(), std::string("what() is not FILE:LINE: message: ") + e.what());
}

}  // namespace hocbs::fuzz
