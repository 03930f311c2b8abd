// libFuzzer target: any bytes as out/manifest.json, which a build and
// `build --check` read as input. Reading gives a manifest or an InputError,
// nothing else (no other exception, no number converted out of range);
// every path it accepts is one inside the folder; and what it reads, it
// writes back and reads again the same. Built by scripts/fuzz.sh.
#include "build/manifest.hpp"
#include "core/error.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    cgem::build::Manifest m;
    try {
        m = cgem::build::parseManifest(text, "fuzz/manifest.json", "fuzz");
    } catch (const cgem::InputError&) {
        return 0;
    }
    for (const cgem::build::ManifestEntry& e : m.outputs)
        if (!cgem::build::whyNotAnOutputPath(e.path).empty()) __builtin_trap();
    const std::string written = cgem::build::manifestText(m);
    if (cgem::build::manifestText(cgem::build::parseManifest(written, "again", "fuzz")) != written) __builtin_trap();
    return 0;
}
