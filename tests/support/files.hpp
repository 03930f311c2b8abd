#pragma once
// Whole-file reads and writes, in binary so the bytes are the file's. Each
// test file had its own (istreambuf_iterator or rdbuf loops, lambdas); these
// throw when the file cannot be opened, so a test expecting a file fails
// naming it instead of comparing with "".
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace cgem::test {

std::string readText(const std::filesystem::path& file);
std::vector<std::uint8_t> readBytes(const std::filesystem::path& file);
// Replaces the file's contents with `text` (any bytes, NUL too).
void writeText(const std::filesystem::path& file, const std::string& text);

}  // namespace cgem::test
