// mapf-certify's SHA-256 on the standard test vectors (FIPS 180-4 examples and the
// NIST/NESSIE set), in one piece and fed in every split.
#include <catch2/catch.hpp>
#include <string>

#include "mapfv/certify/sha256.hpp"

using mapfv::cert::Sha256;
using mapfv::cert::sha256_hex;

namespace {

std::string hex(const std::array<std::uint8_t, 32>& d) {
    std::string out;
    for (std::uint8_t b : d) {
        constexpr std::string_view digits = "0123456789abcdef";
        out += digits[b >> 4];
        out += digits[b & 15];
    }
    return out;
}

}  // namespace

TEST_CASE("certify sha256: standard test vectors", "[certify][sha256]") {
    CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
          "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    CHECK(sha256_hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmn"
                     "opqklmnopqrlmnopqrsmnopqrstnopqrstu") ==
          "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
    CHECK(sha256_hex(std::string(1'000'000, 'a')) ==
          "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    CHECK(sha256_hex("The quick brown fox jumps over the lazy dog") ==
          "d7a8fbb307d7809469ca9abcb0082e4f8d5651e46d3cdb762d02d0bf37c9e592");
}

TEST_CASE("certify sha256: padding boundaries and incremental updates agree", "[certify][sha256]") {
    // Lengths around the 55/56/64-byte padding boundaries, fed whole and in two parts.
    for (std::size_t n : {55, 56, 57, 63, 64, 65, 119, 120, 127, 128, 129}) {
        std::string msg;
        for (std::size_t i = 0; i < n; ++i) msg += static_cast<char>('a' + i % 26);
        const std::string whole = sha256_hex(msg);
        for (std::size_t cut = 0; cut <= n; cut += 7) {
            Sha256 s;
            s.update(std::string_view(msg).substr(0, cut));
            s.update(std::string_view(msg).substr(cut));
            CHECK(hex(s.finish()) == whole);
        }
    }
    // 64 x "a" is a known vector too.
    CHECK(sha256_hex(std::string(64, 'a')) ==
          "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
    Sha256 s;
    s.update("ab");
    s.finish();
    s.reset();
    s.update("abc");
    CHECK(hex(s.finish()) == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}
