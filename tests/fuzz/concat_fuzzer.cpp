// libFuzzer target: any bytes as a part given to `cgem concat`, which
// joins files from anywhere (other machines' renders). The first byte picks
// the container (.mp4, .webm, .avi), the rest is the file, joined alone and
// then after itself. The only outcomes are a join, an InputError or a
// RuntimeError; a failed join leaves nothing under the output's name and no
// temporary anywhere. Built by scripts/fuzz.sh.
#include "core/error.hpp"
#include "encode/concat.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const fs::path dir = [] {
        std::string pattern = (fs::temp_directory_path() / "cgem-fuzz-concat-XXXXXX").string();
        if (!::mkdtemp(pattern.data())) std::abort();
        return fs::path(pattern);
    }();
    if (size < 1) return 0;
    for (const auto& e : fs::directory_iterator(dir)) fs::remove_all(e.path());  // the last input's files
    static const char* const kExtensions[] = {".mp4", ".webm", ".avi"};
    const std::string ext = kExtensions[data[0] % 3];
    const fs::path part = dir / ("part" + ext), output = dir / ("joined" + ext);
    {
        std::ofstream out(part, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    }
    for (const std::vector<std::string>& parts :
         {std::vector<std::string>{part.string()}, std::vector<std::string>{part.string(), part.string()}}) {
        std::error_code ec;
        fs::remove(output, ec);
        try {
            cgem::encode::concatParts(parts, output.string());
        } catch (const cgem::InputError&) {
            if (fs::exists(output)) __builtin_trap();  // a failed join leaves nothing under the name
        } catch (const cgem::RuntimeError&) {
            if (fs::exists(output)) __builtin_trap();
        }
    }
    // Nothing but the part and (perhaps) the join: no temporary left behind.
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name != part.filename().string() && name != output.filename().string()) __builtin_trap();
    }
    return 0;
}
