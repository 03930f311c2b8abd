#pragma once
// Still images for the media commands, through the image-file plugin
// (cgem-imageio.so, found beside the binary or in ../libexec/cgem/), which is
// loaded on first use: `render` never pays for OpenImageIO's libraries. The
// functions are those of imageio_plugin/oiio_images.hpp, with the same errors.
#include "core/image.hpp"

#include <string>

namespace cgem::imageio {

// Loads the plugin now (a command calls it before rendering, so a missing
// plugin fails in milliseconds rather than after the frame); RuntimeError
// naming where it looked when it cannot.
void load();

void writeStill(const std::string& path, const ImageRGBA8& image);
ImageRGBA8 readImage(const std::string& path);

}  // namespace cgem::imageio
