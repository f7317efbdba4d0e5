// An image is written beside its target and renamed over it: a process that dies mid-write
// (here: killed by SIGXFSZ when the file outgrows RLIMIT_FSIZE, in a death-test child) or a
// write that fails leaves the old file byte for byte as it was.
#include "image/image_files.h"

#include "image/image_io.h"
#include "image/replacing_file.h"
#include "util/error.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>

#include <unistd.h>
#include <csignal>
#include <cstdlib>

namespace luz::test {
namespace {

namespace fs = std::filesystem;

// Noise compresses badly: a PNG of it is about 3 bytes a pixel, far above the size limit below.
Image noise(int w, int h) { return encoder_film(w, h); }

constexpr rlim_t kFileSizeLimit = 4096;

void limit_file_size() {
    const rlimit limit{kFileSizeLimit, kFileSizeLimit};
    setrlimit(RLIMIT_FSIZE, &limit);
}

std::vector<std::string> names_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

class ReplacingFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        GTEST_FLAG_SET(death_test_style, "threadsafe");
        dir = own_test_dir("image", true);
        target = dir / "out.png";
        write_bytes(target, old_contents);
    }
    fs::path dir, target;
    const std::string old_contents = "the old image, which must survive";
};

TEST_F(ReplacingFileTest, AProcessKilledMidWriteLeavesTheOldFileWhole) {
    EXPECT_EXIT(
        {
            limit_file_size();
            write_image(target.string(), noise(256, 256));
            std::exit(0);  // not reached: the write outgrows the limit
        },
        ::testing::KilledBySignal(SIGXFSZ), "");
    EXPECT_EQ(file_bytes(target), old_contents);
}

TEST_F(ReplacingFileTest, AFailedWriteLeavesTheOldFileAndNoTemporaryFile) {
    EXPECT_EXIT(
        {
            std::signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG
            limit_file_size();
            try {
                write_image(target.string(), noise(256, 256));
            } catch (const UserError& e) {
                const bool names_it =
                    std::string(e.what()).find(target.string() + ": cannot write: File too large") == 0;
                std::exit(names_it ? 0 : 2);
            }
            std::exit(1);
        },
        ::testing::ExitedWithCode(0), "");
    EXPECT_EQ(file_bytes(target), old_contents);
    EXPECT_THAT(names_in(dir), ::testing::ElementsAre("out.png"));
}

// What the interrupt handler does when a second Ctrl-C ends the process mid-write.
TEST_F(ReplacingFileTest, ASignalHandlerCanRemoveTheUnfinishedFile) {
    EXPECT_EXIT(
        {
            std::signal(SIGXFSZ, [](int) {
                remove_unfinished_file();
                _exit(0);
            });
            limit_file_size();
            write_image(target.string(), noise(256, 256));
            std::exit(1);
        },
        ::testing::ExitedWithCode(0), "");
    EXPECT_EQ(file_bytes(target), old_contents);
    EXPECT_THAT(names_in(dir), ::testing::ElementsAre("out.png"));
}

TEST_F(ReplacingFileTest, ASuccessfulWriteReplacesTheFileAndLeavesNothingElse) {
    write_image(target.string(), noise(16, 16));
    EXPECT_NE(file_bytes(target), old_contents);
    EXPECT_EQ(file_bytes(target).substr(1, 3), "PNG");
    EXPECT_THAT(names_in(dir), ::testing::ElementsAre("out.png"));
}

TEST_F(ReplacingFileTest, TheOldFilesPermissionsStay) {
    ASSERT_EQ(chmod(target.c_str(), 0640), 0);
    write_image(target.string(), noise(16, 16));
    struct stat st {};
    ASSERT_EQ(stat(target.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u);
}

TEST_F(ReplacingFileTest, ASymlinkStaysALinkAndItsFileIsReplaced) {
    const fs::path link = dir / "link.png";
    fs::create_symlink("out.png", link);
    write_image(link.string(), noise(16, 16));
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(file_bytes(target).substr(1, 3), "PNG");
    EXPECT_THAT(names_in(dir), ::testing::ElementsAre("link.png", "out.png"));
}

TEST_F(ReplacingFileTest, TheTemporaryFileIsHiddenBesideTheTargetWithItsExtension) {
    const ReplacingFile f(target.string());
    const fs::path temp = f.temp_path();
    EXPECT_EQ(temp.parent_path(), dir);
    EXPECT_THAT(temp.filename().string(), ::testing::StartsWith(".out.png.luz-tmp-" + std::to_string(getpid()) + "-"));
    EXPECT_EQ(temp.extension(), ".png");
}

TEST_F(ReplacingFileTest, UncommittedTemporaryFilesAreRemoved) {
    std::string temp;
    {
        ReplacingFile f(target.string());
        temp = f.temp_path();
        write_bytes(temp, "half an image");
    }
    EXPECT_FALSE(fs::exists(temp));
    EXPECT_EQ(file_bytes(target), old_contents);
}

// /proc takes no new file, even from root: the message says why the image cannot be written.
TEST(ReplacingFileFolder, AFolderThatTakesNoNewFileIsAnErrorNamingTheTarget) {
    try {
        ReplacingFile f("/proc/luz-test.png");
        FAIL() << "a temporary file was made in /proc";
    } catch (const UserError& e) {
        EXPECT_THAT(e.what(), ::testing::StartsWith("/proc/luz-test.png: cannot create a file in the folder /proc"));
    }
}

}  // namespace
}  // namespace luz::test
