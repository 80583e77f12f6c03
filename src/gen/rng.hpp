// A portable deterministic random source for the generators: std::mt19937_64 (whose
// output sequence the C++ standard fixes) with explicit integer -> range mappings,
// because std::uniform_int_distribution and std::shuffle are implementation-defined
// and would make "seed 1" mean different instances on different standard libraries.
#pragma once

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace hocbs::gen {

class Rng {
  public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}

    std::uint64_t next() { return engine_(); }

    // Uniform in [0, n); requires n > 0. Rejection sampling removes the modulo bias.
    std::uint64_t below(std::uint64_t n) {
        const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;  // a multiple of n
        std::uint64_t x = engine_();
        while (x >= limit) x = engine_();
        return x % n;
    }
    int below(int n) { return static_cast<int>(below(static_cast<std::uint64_t>(n))); }

    bool coin() { return (engine_() >> 63) != 0; }

    // Fisher-Yates with below(): the same permutation on every platform.
    template <class T>
    void shuffle(std::vector<T>& v) {
        for (std::size_t i = v.size(); i > 1; --i) {
            const std::size_t j = static_cast<std::size_t>(below(static_cast<std::uint64_t>(i)));
            std::swap(v[i - 1], v[j]);
        }
    }

  private:
    std::mt19937_64 engine_;
};

}  // namespace hocbs::gen
