#pragma once
// A scratch folder per test. The tests that write files each had their own
// (fixtures' SetUp and TearDown, structs, folders named by PID and removed by
// hand, so left behind when an ASSERT returned early); this one is made by
// mkdtemp, so no two tests, runs or processes share one, and is removed with
// everything in it however the test ends.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace cgem::test {

class TempDir {
public:
    // Under the system's temporary folder, named `prefix` and six random
    // characters, so that one left behind (a crash) says whose it was.
    explicit TempDir(const std::string& prefix = "cgem-test-");
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::filesystem::path& name) const { return path_ / name; }
    // The names of the folder's entries, sorted: what a test expects to be left.
    std::vector<std::string> entries() const;

private:
    std::filesystem::path path_;
};

// A fixture whose every test has a TempDir of its own, named after the test:
// what the command-line tests' fixtures each wrote out.
class TempDirTest : public ::testing::Test {
protected:
    TempDirTest();
    // The path of `name` in the folder, as the command line takes it.
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    // Writes `text` to `name` in the folder; returns its path.
    std::string write(const std::string& name, const std::string& text) const;

    TempDir tmp_;
    const std::filesystem::path dir_ = tmp_.path();
};

}  // namespace cgem::test
