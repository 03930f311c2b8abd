#pragma once
// The interface between cgem-media and its image-file plugin (cgem-imageio.so,
// which links OpenImageIO and its ~120 libraries, loaded only when a still or
// sheet is written or an image read, so that `render` starts without them).
// Errors come back as a kind and a message rather than as exceptions, which
// stay on their own side of the boundary.
#include "core/image.hpp"

#include <string>

namespace cgem::imageio::plugin {

enum Result : int { kOk = 0, kInputError = 1, kRuntimeError = 2 };

using WriteStillFn = int (*)(const std::string& path, const ImageRGBA8& image, std::string& error);
using ReadImageFn = int (*)(const std::string& path, ImageRGBA8& image, std::string& error);

inline constexpr const char* kFileName = "cgem-imageio.so";
inline constexpr const char* kWriteStill = "cgem_imageio_write_still";
inline constexpr const char* kReadImage = "cgem_imageio_read_image";

}  // namespace cgem::imageio::plugin
