// The part tag: which frames of what a video holds, as concat reads it.
#include "encode/part_tag.hpp"

#include <gtest/gtest.h>

namespace cgem::encode {
namespace {

TEST(PartTag, ReadsBackWhatItWrites) {
    for (const PartTag& t : {PartTag{0, 59, 60, "92b084dd05dc8ae9"}, PartTag{180, 359, 555, "0123456789abcdef"},
                             PartTag{7, 7, 8, "a"}, PartTag{0, 999999999999, 1000000000000, "ff"}}) {
        const std::string text = formatPartTag(t);
        const std::optional<PartTag> back = parsePartTag(text);
        ASSERT_TRUE(back.has_value()) << text;
        EXPECT_EQ(*back, t) << text;
    }
    EXPECT_EQ(formatPartTag({180, 359, 555, "3fa2"}), "cgem frames 180-359 of 555, source 3fa2");
}

TEST(PartTag, AnythingElseIsNoTag) {
    for (const char* text : {"", "Lavf59.27.100", "cgem frames 0-59 of 60",  // no source
                             "cgem frames 0-59 of 60, source ",  // empty source
                             "cgem frames 0-59 of 60, source xyz",  // not hex
                             "cgem frames 10-9 of 60, source ab",  // backwards
                             "cgem frames 0-60 of 60, source ab",  // past the end
                             "cgem frames -1-9 of 60, source ab", "cgem frames 01-9 of 60, source ab",
                             "cgem frames 0-9 of 9999999999999999999, source ab",  // would overflow
                             "cgem frames 0-9 of 60, source ab ", " cgem frames 0-9 of 60, source ab"})
        EXPECT_FALSE(parsePartTag(text).has_value()) << '"' << text << '"';
}

}  // namespace
}  // namespace cgem::encode
