#include "support/temp_dir.hpp"

#include "support/files.hpp"

#include <algorithm>
#include <cerrno>
#include <system_error>

#include <stdlib.h>

namespace cgem::test {

namespace fs = std::filesystem;

TempDir::TempDir(const std::string& prefix) {
    std::string pattern = (fs::temp_directory_path() / (prefix + "XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr)
        throw std::system_error(errno, std::generic_category(), "cannot make a folder " + pattern);
    path_ = pattern;
}

TempDir::~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
}

std::vector<std::string> TempDir::entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

namespace {
std::string currentTestName() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return info ? std::string(info->test_suite_name()) + "." + info->name() + "-" : "test-";
}
}  // namespace

TempDirTest::TempDirTest() : tmp_("cgem-" + currentTestName()) {}

std::string TempDirTest::write(const std::string& name, const std::string& text) const {
    writeText(dir_ / name, text);
    return path(name);
}

}  // namespace cgem::test
