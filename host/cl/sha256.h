// SHA-256 through OpenSSL's EVP interface: the program cache's key and its payload checksum.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace luz {

using Digest = std::array<unsigned char, 32>;

class Sha256 {
public:
    Sha256();
    ~Sha256();
    Sha256(const Sha256&) = delete;
    Sha256& operator=(const Sha256&) = delete;

    Sha256& add(const void* data, std::size_t size);
    Sha256& add(std::string_view text) { return add(text.data(), text.size()); }
    // A length-prefixed field, so that ("ab", "c") and ("a", "bc") hash differently.
    Sha256& add_field(std::string_view text);
    Digest finish();

private:
    void* ctx_;  // EVP_MD_CTX, kept out of this header
};

Digest sha256(const void* data, std::size_t size);
std::string hex(const Digest& digest);

}  // namespace luz
