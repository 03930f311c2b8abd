// cgem-imageio.so: the image-file functions of src/imageio behind the plugin
// interface (imageio/plugin_abi.hpp).
#include "core/error.hpp"
#include "imageio/plugin_abi.hpp"
#include "imageio_plugin/oiio_images.hpp"

namespace {

using namespace cgem::imageio::plugin;

template <class Work>
int guarded(std::string& error, Work&& work) {
    try {
        work();
        return kOk;
    } catch (const cgem::InputError& e) {
        error = e.what();
        return kInputError;
    } catch (const std::exception& e) {
        error = e.what();
        return kRuntimeError;
    }
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int cgem_imageio_write_still(const std::string& path,
                                                                    const cgem::ImageRGBA8& image, std::string& error) {
    return guarded(error, [&] { cgem::imageio::oiio::writeStill(path, image); });
}

__attribute__((visibility("default"))) int cgem_imageio_read_image(const std::string& path, cgem::ImageRGBA8& image,
                                                                   std::string& error) {
    return guarded(error, [&] { image = cgem::imageio::oiio::readImage(path); });
}

}  // extern "C"

// The table's types and the definitions above must agree.
static_assert(std::is_same_v<decltype(&cgem_imageio_write_still), WriteStillFn>);
static_assert(std::is_same_v<decltype(&cgem_imageio_read_image), ReadImageFn>);
