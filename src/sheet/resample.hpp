#pragma once
// Scales a picture to another size with the filters OpenImageIO's resize
// picks (which the sheet used before): Lanczos-3 reaching three output pixels
// either side when shrinking, Blackman-Harris three input pixels wide when
// enlarging; but as two one-dimensional passes with weights worked out once
// per column and row. OpenImageIO weighs the whole 2D window for every pixel,
// which took about 1.4 s for each 2400x1800 figure shrunk into a sheet cell.
#include "core/image.hpp"

namespace cgem::sheet {

// width and height at least 1 (InputError otherwise); the same size gives the
// picture unchanged. Channels are filtered as stored, as OpenImageIO does,
// alpha like the others; pixels outside the picture are not made up (the
// weights of those inside are renormalised).
ImageRGBA8 resample(const ImageRGBA8& image, int width, int height);

}  // namespace cgem::sheet
