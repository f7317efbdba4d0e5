// The cache's folder, key and entry files, without a device: every check of an entry, and
// atomic writes under concurrent readers.
#include "cl/binary_cache.h"

#include "cl_test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

using ::testing::HasSubstr;

namespace luz {
namespace {

CacheKeyParts parts() {
    return {"__kernel void k() {}",
            "-DX=1",
            "Portable Computing Language",
            "OpenCL 3.0 PoCL 3.1",
            "pthread-skylake",
            "OpenCL 3.0 PoCL HSTR",
            "3.1",
            ""};
}

TEST(CacheKey, ChangesWithEveryPart) {
    const Digest base = cache_key(parts());
    EXPECT_EQ(cache_key(parts()), base);  // deterministic
    std::string CacheKeyParts::*fields[] = {&CacheKeyParts::source,         &CacheKeyParts::options,
                                            &CacheKeyParts::platform_name,  &CacheKeyParts::platform_version,
                                            &CacheKeyParts::device_name,    &CacheKeyParts::device_version,
                                            &CacheKeyParts::driver_version, &CacheKeyParts::binary_form};
    for (auto field : fields) {
        CacheKeyParts p = parts();
        p.*field += " ";
        EXPECT_NE(cache_key(p), base);
    }
    // Fields are length-prefixed: moving text from one field to the next changes the key.
    CacheKeyParts shifted = parts();
    shifted.source += "-D";
    shifted.options = "X=1";
    EXPECT_NE(cache_key(shifted), base);
}

TEST(Sha256, KnownDigests) {
    // FIPS 180-2 test vectors.
    EXPECT_EQ(hex(sha256("abc", 3)), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(hex(sha256("", 0)), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(CacheDir, OptionsThenLuzCacheDirThenXdgThenHome) {
    std::string why;
    {
        test::ScopedEnv a("LUZ_CACHE_DIR", "/tmp/luz-a");
        test::ScopedEnv x("XDG_CACHE_HOME", "/tmp/xdg");
        EXPECT_EQ(cache_dir({true, "/tmp/explicit"}, why).value(), "/tmp/explicit");
        EXPECT_EQ(cache_dir({}, why).value(), "/tmp/luz-a");
    }
    {
        test::ScopedEnv a("LUZ_CACHE_DIR", std::nullopt);
        test::ScopedEnv x("XDG_CACHE_HOME", "/tmp/xdg");
        EXPECT_EQ(cache_dir({}, why).value(), "/tmp/xdg/luz");
    }
    {
        test::ScopedEnv a("LUZ_CACHE_DIR", std::nullopt);
        test::ScopedEnv x("XDG_CACHE_HOME", std::nullopt);
        test::ScopedEnv h("HOME", "/home/someone");
        EXPECT_EQ(cache_dir({}, why).value(), "/home/someone/.cache/luz");
    }
    {
        // A relative XDG_CACHE_HOME is invalid by the XDG rules and ignored.
        test::ScopedEnv a("LUZ_CACHE_DIR", std::nullopt);
        test::ScopedEnv x("XDG_CACHE_HOME", "relative/xdg");
        test::ScopedEnv h("HOME", "/home/someone");
        EXPECT_EQ(cache_dir({}, why).value(), "/home/someone/.cache/luz");
    }
}

TEST(CacheDir, OffOrNowhere) {
    std::string why;
    EXPECT_FALSE(cache_dir({false, "/tmp/x"}, why));
    EXPECT_THAT(why, HasSubstr("off"));
    test::ScopedEnv a("LUZ_CACHE_DIR", std::nullopt);
    test::ScopedEnv x("XDG_CACHE_HOME", std::nullopt);
    test::ScopedEnv h("HOME", std::nullopt);
    EXPECT_FALSE(cache_dir({}, why));
    EXPECT_THAT(why, HasSubstr("HOME"));
}

// A relative folder would depend on the working directory.
TEST(CacheDir, RelativeFoldersAreRefused) {
    std::string why;
    EXPECT_FALSE(cache_dir({true, "cache"}, why));
    EXPECT_THAT(why, HasSubstr("\"cache\" is not an absolute path"));
    test::ScopedEnv a("LUZ_CACHE_DIR", "rel/cache");
    EXPECT_FALSE(cache_dir({}, why));
    EXPECT_THAT(why, HasSubstr("LUZ_CACHE_DIR \"rel/cache\""));
}

std::vector<unsigned char> payload(std::size_t n, unsigned seed) {
    std::vector<unsigned char> p(n);
    for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<unsigned char>((i * 131 + seed * 7) ^ (i >> 3));
    return p;
}

class CacheEntry : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = test::fresh_output_dir();
        key_ = cache_key(parts());
        file_ = cache_entry_path(dir_, key_);
        ASSERT_EQ(store_cache_entry(dir_, key_, binary_), "");
    }
    std::vector<unsigned char> bytes() const {
        const std::string s = test::read_file(file_);
        return {s.begin(), s.end()};
    }
    void put(const std::vector<unsigned char>& b) const { test::write_file(file_, std::string(b.begin(), b.end())); }
    void expect_corrupt(const std::string& problem) const {
        const CacheLoad r = load_cache_entry(file_, key_);
        EXPECT_EQ(r.status, CacheLoad::Status::Corrupt);
        EXPECT_THAT(r.problem, HasSubstr(problem));
        EXPECT_TRUE(r.binary.empty());
    }
    std::filesystem::path dir_, file_;
    Digest key_{};
    std::vector<unsigned char> binary_ = payload(5000, 1);
};

TEST_F(CacheEntry, RoundTrip) {
    EXPECT_EQ(file_.filename().string(), hex(key_) + ".clbin");
    EXPECT_EQ(std::filesystem::file_size(file_), cache_header_bytes + binary_.size());
    const CacheLoad r = load_cache_entry(file_, key_);
    ASSERT_EQ(r.status, CacheLoad::Status::Ok) << r.problem;
    EXPECT_EQ(r.binary, binary_);
    // Nothing but the entry is left in the folder (the temporary file was renamed).
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), std::filesystem::directory_iterator()), 1);
}

TEST_F(CacheEntry, MissingIsAMissNotCorrupt) {
    const CacheLoad r = load_cache_entry(dir_ / "nothing.clbin", key_);
    EXPECT_EQ(r.status, CacheLoad::Status::Missing);
}

TEST_F(CacheEntry, TruncatedPayload) {
    std::vector<unsigned char> b = bytes();
    b.resize(b.size() - 1);
    put(b);
    expect_corrupt("truncated");
}

TEST_F(CacheEntry, TruncatedHeader) {
    std::vector<unsigned char> b = bytes();
    b.resize(40);
    put(b);
    expect_corrupt("shorter than its header");
}

TEST_F(CacheEntry, EmptyFile) {
    put({});
    expect_corrupt("shorter than its header");
}

TEST_F(CacheEntry, FlippedPayloadByte) {
    std::vector<unsigned char> b = bytes();
    b[cache_header_bytes + binary_.size() / 2] ^= 0x10;
    put(b);
    expect_corrupt("checksum");
}

TEST_F(CacheEntry, BadMagic) {
    std::vector<unsigned char> b = bytes();
    b[0] = 'X';
    put(b);
    expect_corrupt("magic");
}

TEST_F(CacheEntry, OtherFormatVersion) {
    std::vector<unsigned char> b = bytes();
    b[8] = static_cast<unsigned char>(cache_format_version + 1);
    put(b);
    expect_corrupt("format version");
}

TEST_F(CacheEntry, KeyMismatch) {
    // A good entry under another key's name.
    Digest other = key_;
    other[0] ^= 1;
    EXPECT_EQ(load_cache_entry(file_, other).status, CacheLoad::Status::Corrupt);
    EXPECT_THAT(load_cache_entry(file_, other).problem, HasSubstr("key"));
}

TEST_F(CacheEntry, HugeSizeInHeaderIsNotAllocated) {
    std::vector<unsigned char> b = bytes();
    for (int i = 0; i < 8; ++i) b[48 + i] = 0xff;
    put(b);
    expect_corrupt("header says");
}

TEST_F(CacheEntry, FolderThatCannotBeCreated) {
    const std::filesystem::path blocker = dir_ / "a-file";
    test::write_file(blocker, "not a folder");
    const std::string trouble = store_cache_entry(blocker / "cache", key_, binary_);
    EXPECT_THAT(trouble, HasSubstr("cannot create the cache folder"));
}

// Writers replace the entry again and again while readers load it: a reader must see either no
// entry or a whole one, never a half-written one. (A plain write to the final name fails this.)
TEST_F(CacheEntry, ReadersNeverSeeAHalfWrittenEntry) {
    const std::vector<unsigned char> big_a = payload(1 << 20, 2), big_b = payload((1 << 20) + 1000, 3);  // sizes differ
    std::atomic<bool> done{false};
    std::atomic<int> ok{0}, corrupt{0};
    std::vector<std::thread> threads;
    for (int w = 0; w < 2; ++w)
        threads.emplace_back([&, w] {
            for (int i = 0; i < 40; ++i) EXPECT_EQ(store_cache_entry(dir_, key_, w ? big_a : big_b), "");
        });
    for (int r = 0; r < 2; ++r)
        threads.emplace_back([&] {
            while (!done) {
                const CacheLoad l = load_cache_entry(file_, key_);
                if (l.status == CacheLoad::Status::Ok)
                    ++ok;
                else if (l.status == CacheLoad::Status::Corrupt)
                    ++corrupt;
            }
        });
    threads[0].join();
    threads[1].join();
    done = true;
    threads[2].join();
    threads[3].join();
    EXPECT_EQ(corrupt.load(), 0);
    EXPECT_GT(ok.load(), 0);
    const CacheLoad last = load_cache_entry(file_, key_);
    ASSERT_EQ(last.status, CacheLoad::Status::Ok);
    EXPECT_TRUE(last.binary == big_a || last.binary == big_b);
    // No temporary files are left behind.
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), std::filesystem::directory_iterator()), 1);
}

}  // namespace
}  // namespace luz
