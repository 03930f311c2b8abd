#pragma once
// Writes images to still-image files through OpenImageIO. Knows nothing of scenes.
#include "core/image.hpp"

#include <string>

namespace cgem::imageio::oiio {

// Writes the image (RGBA8, rows top to bottom) to path; the format follows the
// extension (.png, .tif, .exr, .jpg ...). Atomic: the file appears under its
// name only when complete. Throws InputError for an unsupported extension,
// RuntimeError when OpenImageIO fails.
void writeStill(const std::string& path, const ImageRGBA8& image);

// Reads an image file into RGBA8 (alpha 255 when the file has none). Throws
// RuntimeError when OpenImageIO fails.
// Refuses (InputError) an image larger than a frame may be.
ImageRGBA8 readImage(const std::string& path);

}  // namespace cgem::imageio::oiio
