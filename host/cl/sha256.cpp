#include "cl/sha256.h"

#include "util/error.h"

#include <openssl/evp.h>

namespace luz {

namespace {

EVP_MD_CTX* evp(void* p) { return static_cast<EVP_MD_CTX*>(p); }

}  // namespace

Sha256::Sha256() : ctx_(EVP_MD_CTX_new()) {
    if (!ctx_ || EVP_DigestInit_ex(evp(ctx_), EVP_sha256(), nullptr) != 1) {
        EVP_MD_CTX_free(evp(ctx_));
        throw InternalError("OpenSSL: cannot start a SHA-256 digest");
    }
}

Sha256::~Sha256() { EVP_MD_CTX_free(evp(ctx_)); }

Sha256& Sha256::add(const void* data, std::size_t size) {
    if (size > 0 && EVP_DigestUpdate(evp(ctx_), data, size) != 1) throw InternalError("OpenSSL: SHA-256 update failed");
    return *this;
}

Sha256& Sha256::add_field(std::string_view text) {
    unsigned char length[8];
    const std::uint64_t n = text.size();
    for (int i = 0; i < 8; ++i) length[i] = static_cast<unsigned char>(n >> (8 * i));
    return add(length, sizeof length).add(text);
}

Digest Sha256::finish() {
    Digest d{};
    unsigned size = 0;
    if (EVP_DigestFinal_ex(evp(ctx_), d.data(), &size) != 1 || size != d.size())
        throw InternalError("OpenSSL: SHA-256 final failed");
    return d;
}

Digest sha256(const void* data, std::size_t size) { return Sha256().add(data, size).finish(); }

std::string hex(const Digest& digest) {
    static const char digits[] = "0123456789abcdef";
    std::string s;
    for (unsigned char b : digest) s.append({digits[b >> 4], digits[b & 15]});
    return s;
}

}  // namespace luz
