#include "imageio_plugin/oiio_images.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"

#include <algorithm>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

namespace cgem::imageio::oiio {

namespace OIIO = OIIO_NAMESPACE;

// Encoded into memory first, then written by the one atomic writer: a full disk
// is an error and never a truncated still under the final name, and no
// library (libjpeg calls exit() on a write error) writes to the disk itself.
void writeStill(const std::string& path, const ImageRGBA8& image) {
    OIIO::Filesystem::IOVecOutput memory;
    auto writer = OIIO::ImageOutput::create(path, &memory);  // chooses the format by the final name
    if (!writer)
        throw InputError("cannot write still '" + path + "': " + OIIO::geterror() + " (use .png, .tif, .jpg or .exr)");
    if (!writer->supports("ioproxy"))
        throw InputError("cannot write still '" + path + "': OpenImageIO's " + writer->format_name() +
                         " writer cannot encode to memory (use .png, .tif, .jpg or .exr)");
    OIIO::ImageSpec spec(image.width(), image.height(), 4, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("Software", "cgem");
    if (!writer->open(path, spec, OIIO::ImageOutput::Create))
        throw RuntimeError("OpenImageIO could not start encoding " + path + ": " + writer->geterror());
    if (!writer->write_image(OIIO::TypeDesc::UINT8, image.data()))
        throw RuntimeError("OpenImageIO could not encode " + path + ": " + writer->geterror());
    if (!writer->close()) throw RuntimeError("OpenImageIO could not finish " + path + ": " + writer->geterror());
    const std::vector<unsigned char>& bytes = memory.buffer();
    if (bytes.empty()) throw RuntimeError("OpenImageIO encoded " + path + " to nothing");
    writeFileAtomically(path, bytes.data(), bytes.size(), "still");
}

ImageRGBA8 readImage(const std::string& path) {
    auto reader = OIIO::ImageInput::open(path);
    if (!reader) throw RuntimeError("OpenImageIO could not open " + path + ": " + OIIO::geterror());
    const OIIO::ImageSpec& spec = reader->spec();
    if (spec.width < 1 || spec.height < 1 || spec.width > kMaxFrameSide || spec.height > kMaxFrameSide ||
        spec.nchannels < 1 || spec.nchannels > 16)
        throw InputError(path + ": a " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                         " image with " + std::to_string(spec.nchannels) + " channels; images of 1.." +
                         std::to_string(kMaxFrameSide) + " a side are read");
    ImageRGBA8 image(spec.width, spec.height);
    // Read in bands of rows, each expanded to RGBA as it comes: the file's
    // own channels are never held whole beside the image (a 16384x16384 RGB
    // picture would take 768 MiB more at its peak).
    const int n = spec.nchannels;
    const std::size_t pixelBytes = static_cast<std::size_t>(n);  // a byte a channel
    const std::size_t rowBytes = static_cast<std::size_t>(spec.width) * pixelBytes;
    constexpr int kBandRows = 64;
    std::vector<unsigned char> band(rowBytes * kBandRows);
    for (int y0 = 0; y0 < spec.height; y0 += kBandRows) {
        const int y1 = std::min(spec.height, y0 + kBandRows);
        if (!reader->read_scanlines(0, 0, spec.y + y0, spec.y + y1, 0, 0, n, OIIO::TypeDesc::UINT8, band.data()))
            throw RuntimeError("OpenImageIO could not read " + path + ": " + reader->geterror());
        for (int y = y0; y < y1; ++y)
            for (int x = 0; x < spec.width; ++x) {
                const unsigned char* p =
                    &band[static_cast<std::size_t>(y - y0) * rowBytes + static_cast<std::size_t>(x) * pixelBytes];
                Rgba8 c;
                c.r = p[0];
                c.g = n > 1 ? p[1] : p[0];
                c.b = n > 2 ? p[2] : p[0];
                c.a = n > 3 ? p[3] : 255;
                image.set(x, y, c);
            }
    }
    reader->close();
    return image;
}

}  // namespace cgem::imageio::oiio
