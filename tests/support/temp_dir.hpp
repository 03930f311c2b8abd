#pragma once
// A scratch folder per test. The tests that write files each had their own
// (fixtures' SetUp and TearDown, structs, folders named by PID and removed by
// hand, so left behind when an ASSERT returned early); this one is made by
// mkdtemp, so no two tests, runs or processes share one, and is removed with
// everything in it however the test ends.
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

}  // namespace cgem::test
