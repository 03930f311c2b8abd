#include "imageio/image_files.hpp"

#include "core/error.hpp"
#include "core/helper_paths.hpp"
#include "imageio/plugin_abi.hpp"

#include <dlfcn.h>

#include <mutex>

namespace cgem::imageio {

namespace {

struct Plugin {
    plugin::WriteStillFn writeStill = nullptr;
    plugin::ReadImageFn readImage = nullptr;
};

// Loaded once, kept for the life of the process (OpenImageIO's own state
// lives as long).
const Plugin& loaded() {
    static Plugin table;
    static std::string failure;
    static std::once_flag once;
    std::call_once(once, [] {
        const auto tried = helperCandidates(plugin::kFileName);
        std::string why;
        for (const auto& candidate : tried) {
            void* handle = ::dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
            if (!handle) {
                if (const char* e = ::dlerror(); e && std::filesystem::exists(candidate)) why = e;
                continue;
            }
            auto find = [&](const char* name) {
                void* symbol = ::dlsym(handle, name);
                if (!symbol) failure = candidate.string() + " has no " + name + " (a plugin from another cgem?)";
                return symbol;
            };
            table.writeStill = reinterpret_cast<plugin::WriteStillFn>(find(plugin::kWriteStill));
            table.readImage = reinterpret_cast<plugin::ReadImageFn>(find(plugin::kReadImage));
            return;
        }
        failure = std::string("image files need ") + plugin::kFileName + ", which could not be loaded" +
                  (why.empty() ? "" : ": " + why) + (tried.empty() ? "" : " " + lookedFor(tried));
    });
    if (!failure.empty()) throw RuntimeError(failure);
    return table;
}

void rethrow(int result, const std::string& error) {
    if (result == plugin::kInputError) throw InputError(error);
    if (result != plugin::kOk) throw RuntimeError(error);
}

}  // namespace

void load() { loaded(); }

void writeStill(const std::string& path, const ImageRGBA8& image) {
    std::string error;
    rethrow(loaded().writeStill(path, image, error), error);
}

ImageRGBA8 readImage(const std::string& path) {
    std::string error;
    ImageRGBA8 image;
    rethrow(loaded().readImage(path, image, error), error);
    return image;
}

}  // namespace cgem::imageio
