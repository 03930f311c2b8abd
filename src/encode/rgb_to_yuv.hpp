#pragma once
// RGBA to 8-bit limited-range YUV 4:2:0, the pixel format of every lesson
// codec but Cinepak and GIF, in integer arithmetic the compiler vectorizes
// (swscale's exact path took 3 ms a frame at 1280x720; this some 0.5 ms).
// Luma per pixel; chroma from the RGB of the pixels around each chroma
// sample, weighted by where the codec puts it: left-sited (MPEG-2, H.264,
// HEVC, VP9, AV1: on the even columns, between two rows) averages
// columns [1 2 1] over the two rows; centre-sited (H.263, MPEG-4 part 2:
// between columns and rows) averages the 2 x 2 block.
#include "core/image.hpp"

#include <cstdint>

namespace cgem::encode {

enum class YuvMatrix { Bt709, Bt601 };
enum class ChromaSiting { Left, Center };

// planes/strides: Y (width x height), then Cb and Cr ((width + 1) / 2 x
// (height + 1) / 2), as an AVFrame holds them.
void rgbaToYuv420(const ImageRGBA8& image, YuvMatrix matrix, ChromaSiting siting, std::uint8_t* const planes[3],
                  const int strides[3]);

}  // namespace cgem::encode
