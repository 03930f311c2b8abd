// Write-then-rename: temporaries nobody can plant ahead of time, written only
// through the descriptor this process made, synced and checked before the
// rename.
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <set>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace cgem {
namespace {

namespace fs = std::filesystem;

using test::readText;
using test::TempDir;
using test::writeText;

void writeAll(int fd, const std::string& text) {
    ASSERT_EQ(::write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
}

TEST(AtomicFile, TemporaryNamesCannotBeGuessed) {
    TempDir dir;
    std::set<std::string> names;
    for (int i = 0; i < 50; ++i) {
        AtomicOutputPath out(dir / "video.mp4");
        const std::string name = out.tempPath().filename().string();
        names.insert(name);
        // Hidden, the extension last, and nothing of the process in it.
        EXPECT_EQ(name.rfind(".video.tmp-", 0), 0u) << name;
        EXPECT_EQ(name.substr(name.size() - 4), ".mp4") << name;
        EXPECT_EQ(name.find(std::to_string(::getpid())), std::string::npos) << name;
        EXPECT_EQ(name.size(), std::string(".video.tmp-").size() + 16 + 4) << name;
    }
    EXPECT_EQ(names.size(), 50u);  // never the same twice
    EXPECT_TRUE(dir.entries().empty());
}

// The temporary exists from the constructor on, as a new empty regular file
// of this process (not a link, not a file someone else made), and the
// descriptor is that file.
TEST(AtomicFile, TheTemporaryIsMadeNewAndHeldOpen) {
    TempDir dir;
    AtomicOutputPath out(dir / "a.png");
    struct stat named {
    }, held{};
    ASSERT_EQ(::lstat(out.tempPath().c_str(), &named), 0);
    ASSERT_EQ(::fstat(out.fd(), &held), 0);
    EXPECT_TRUE(S_ISREG(named.st_mode));
    EXPECT_EQ(named.st_ino, held.st_ino);
    EXPECT_EQ(named.st_size, 0);
    EXPECT_EQ(named.st_nlink, 1u);
}

// The attack of the issue: a link planted where the temporary will be. With
// names drawn at random nothing can be planted under the name itself, so
// this plants a link under the temporary after it was made (as an attacker
// who can write the directory could): the writes go to the file this
// process made, the victim is never touched, and the commit refuses to move
// the link into the final name.
TEST(AtomicFile, ALinkSwappedInForTheTemporaryIsNeitherWrittenNorCommitted) {
    TempDir dir;
    writeText(dir / "victim", "precious");
    writeText(dir / "out.bin", "the user's old file");
    AtomicOutputPath out(dir / "out.bin");
    ASSERT_EQ(::unlink(out.tempPath().c_str()), 0);
    fs::create_symlink(dir / "victim", out.tempPath());
    writeAll(out.fd(), "attacker-chosen bytes would go here");
    try {
        out.commit("test file");
        ADD_FAILURE() << "commit() moved a swapped-in link into place";
    } catch (const RuntimeError& e) {
        EXPECT_NE(std::string(e.what()).find("was replaced by another file"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("cannot write test file " + (dir / "out.bin").string()), std::string::npos)
            << e.what();
    }
    EXPECT_EQ(readText(dir / "victim"), "precious");
    EXPECT_EQ(readText(dir / "out.bin"), "the user's old file");
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "out.bin")));
}

// A name already taken is never opened, whatever took it: a link to a
// victim (which O_CREAT alone would follow) or a hard link to one (which
// O_NOFOLLOW alone would write through). The tags here are known ahead, as
// an attacker's guess would be; the constructor draws again and the victim
// keeps its bytes.
class PlantedUnderTheName : public ::testing::TestWithParam<bool> {};

TEST_P(PlantedUnderTheName, IsSkippedAndNeverWritten) {
    const bool hardLink = GetParam();
    TempDir dir;
    writeText(dir / "victim", "precious");
    const fs::path planted = dir / temporaryName("out", ".tmp-planted", ".bin");
    if (hardLink)
        fs::create_hard_link(dir / "victim", planted);
    else
        fs::create_symlink(dir / "victim", planted);
    int drawn = 0;
    const TagFunction guessable = [&] {
        return ++drawn == 1 ? std::string(".tmp-planted") : std::string(".tmp-fresh");
    };
    {
        AtomicOutputPath out(dir / "out.bin", {}, guessable);
        EXPECT_EQ(drawn, 2);
        EXPECT_EQ(out.tempPath(), dir / temporaryName("out", ".tmp-fresh", ".bin"));
        writeAll(out.fd(), "new bytes");
        out.commit("test file");
    }
    EXPECT_EQ(readText(dir / "victim"), "precious");
    EXPECT_EQ(readText(dir / "out.bin"), "new bytes");
    EXPECT_EQ(fs::is_symlink(fs::symlink_status(planted)), !hardLink);  // what was planted is left as it was
    EXPECT_EQ(fs::hard_link_count(dir / "victim"), hardLink ? 2u : 1u);
}

INSTANTIATE_TEST_SUITE_P(AtomicFile, PlantedUnderTheName, ::testing::Values(false, true),
                         [](const auto& test) { return test.param ? "AHardLink" : "ASymbolicLink"; });

// Names that are taken every time end in an error that names the file,
// never in writing through one of them.
TEST(AtomicFile, ADirectoryWhoseNamesAreAllTakenIsAnError) {
    TempDir dir;
    writeText(dir / "victim", "precious");
    fs::create_hard_link(dir / "victim", dir / temporaryName("out", ".tmp-same", ".bin"));
    try {
        AtomicOutputPath out(dir / "out.bin", {}, [] { return std::string(".tmp-same"); });
        ADD_FAILURE() << "a temporary was opened under a taken name";
    } catch (const RuntimeError& e) {
        EXPECT_NE(std::string(e.what()).find("cannot create a temporary file for " + (dir / "out.bin").string()),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("File exists"), std::string::npos) << e.what();
    }
    EXPECT_EQ(readText(dir / "victim"), "precious");
}

// writeFileAtomically syncs the file before the rename, with the whole text
// in it; a failing sync stops the rename and leaves no temporary.
TEST(AtomicFile, TheFileIsSyncedCompleteBeforeTheRename) {
    TempDir dir;
    const fs::path path = dir / "manifest.json";
    int syncs = 0;
    writeFileAtomically(path, reinterpret_cast<const unsigned char*>("{\"a\": 1}"), 8, "manifest", [&](int fd) {
        ++syncs;
        struct stat st {};
        EXPECT_EQ(::fstat(fd, &st), 0);
        EXPECT_EQ(st.st_size, 8);  // everything written
        EXPECT_FALSE(fs::exists(path));  // and not yet renamed
        return ::fsync(fd);
    });
    EXPECT_EQ(syncs, 1);
    EXPECT_EQ(readText(path), "{\"a\": 1}");

    writeText(path, "old");
    try {
        writeFileAtomically(path, reinterpret_cast<const unsigned char*>("new"), 3, "manifest", [](int) {
            errno = EIO;
            return -1;
        });
        ADD_FAILURE() << "a failing fsync was ignored";
    } catch (const RuntimeError& e) {
        EXPECT_NE(std::string(e.what()).find("cannot write manifest " + path.string() + ": fsync"), std::string::npos)
            << e.what();
    }
    EXPECT_EQ(readText(path), "old");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"manifest.json"});
}

// A file system that cannot sync (EINVAL: some FUSE and special file
// systems) is not an error.
TEST(AtomicFile, ASyncThatIsNotSupportedIsNoError) {
    TempDir dir;
    writeFileAtomically(dir / "a.txt", reinterpret_cast<const unsigned char*>("x"), 1, "file", [](int) {
        errno = EINVAL;
        return -1;
    });
    EXPECT_EQ(readText(dir / "a.txt"), "x");
}

TEST(AtomicFile, AnAbandonedTemporaryGoesAndAMissingDirectoryIsAnInputError) {
    TempDir dir;
    {
        AtomicOutputPath out(dir / "x.mp4");
        writeAll(out.fd(), "half");
    }
    EXPECT_TRUE(dir.entries().empty());
    EXPECT_THROW(AtomicOutputPath(dir / "no" / "x.mp4"), InputError);
    fs::create_directory(dir / "d");
    EXPECT_THROW(AtomicOutputPath(dir / "d"), InputError);
}

// An abandoned temporary whose name now holds someone else's file leaves that file.
TEST(AtomicFile, AbandoningRemovesOnlyTheFileItMade) {
    TempDir dir;
    fs::path temp;
    {
        AtomicOutputPath out(dir / "x.mp4");
        temp = out.tempPath();
        ASSERT_EQ(::unlink(temp.c_str()), 0);
        writeText(temp, "not ours");
    }
    EXPECT_EQ(readText(temp), "not ours");
}

TEST(AtomicFile, TemporaryNamesStayWithinNameMax) {
    const std::string base(300, 'b');
    const std::string name = temporaryName(base, unpredictableTag(), ".mp4");
    EXPECT_EQ(name.size(), 255u);
    EXPECT_EQ(name.substr(name.size() - 4), ".mp4");
}

TEST(AtomicFile, TemporaryNamesAreRecognised) {
    EXPECT_TRUE(isTemporaryName(temporaryName("spin", unpredictableTag(), ".mp4")));
    EXPECT_TRUE(isTemporaryName(temporaryName("manifest", unpredictableTag(), ".json")));
    EXPECT_TRUE(isTemporaryName(".frames.tmp-0123456789abcdef"));  // a PNG sequence's folder
    EXPECT_TRUE(isTemporaryName(".a.tmp-b.tmp-0123456789abcdef.mp4"));  // ".tmp-" in the name itself
    EXPECT_FALSE(isTemporaryName("spin.mp4"));
    EXPECT_FALSE(isTemporaryName("spin.tmp-0123456789abcdef.mp4"));  // not hidden: a user's file
    EXPECT_FALSE(isTemporaryName(".spin.tmp-4242-0.mp4"));  // too short to be a tag
    EXPECT_FALSE(isTemporaryName(".spin.tmp-0123456789abcdeg.mp4"));  // not hex
    EXPECT_FALSE(isTemporaryName(".spin.tmp-0123456789abcdef0.mp4"));  // seventeen digits
    EXPECT_FALSE(isTemporaryName(".spin.tmp-0123456789ABCDEF.mp4"));  // cgem writes lower case
}

// A temporary is "abandoned" once no process holds it: the writer's flock
// goes with the writer, however it died (here, _exit: no destructor runs,
// as under SIGKILL).
TEST(AtomicFile, ATemporaryIsAbandonedOnlyOnceItsWriterIsGone) {
    TempDir dir;
    {
        AtomicOutputPath live(dir / "live.mp4");
        EXPECT_FALSE(isAbandonedTemporary(live.tempPath(), 0)) << "its writer holds it";
    }
    int report[2];
    ASSERT_EQ(::pipe(report), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        ::close(report[0]);
        auto* left = new AtomicOutputPath(dir / "killed.mp4");  // never destroyed
        const std::string name = left->tempPath().string();
        [[maybe_unused]] const ssize_t n = ::write(report[1], name.data(), name.size());
        ::_exit(0);
    }
    ::close(report[1]);
    char buf[4096];
    const ssize_t n = ::read(report[0], buf, sizeof buf);
    ::close(report[0]);
    ASSERT_GT(n, 0);
    ::waitpid(child, nullptr, 0);
    const fs::path left(std::string(buf, static_cast<std::size_t>(n)));
    ASSERT_TRUE(fs::exists(left));
    EXPECT_TRUE(isAbandonedTemporary(left, 0));
    EXPECT_FALSE(isAbandonedTemporary(left, 3600)) << "changed a moment ago: a writer may be about to lock it";
    // A link under such a name is nobody's temporary: never taken for one.
    const fs::path link = dir / temporaryName("link", unpredictableTag(), ".mp4");
    fs::create_symlink(left, link);
    EXPECT_FALSE(isAbandonedTemporary(link, 0));
}

}  // namespace
}  // namespace cgem
