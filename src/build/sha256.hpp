#pragma once
// SHA-256 (Nettle's), as lower-case hex: file contents for the manifest and
// the content keys of cgem build.
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace cgem::build {

class Sha256 {
public:
    Sha256();
    ~Sha256();
    Sha256(const Sha256&) = delete;
    Sha256& operator=(const Sha256&) = delete;

    Sha256& add(std::string_view bytes);
    // A field of a key: its length first, so ("ab","c") and ("a","bc") differ.
    Sha256& addField(std::string_view bytes);
    std::string hex();  // the digest; the hasher starts over

private:
    struct State;
    std::unique_ptr<State> state_;
};

std::string sha256Hex(std::string_view bytes);
// Throws RuntimeError naming the file when it cannot be read.
std::string sha256OfFile(const std::filesystem::path& file);

}  // namespace cgem::build
