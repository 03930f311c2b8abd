#pragma once
// What a video says about where its frames come from, so `concat` can tell
// parts of one render from anything else: which frames of how many it holds
// and of what source (an opaque digest its maker chose: for cgem render, the
// scene and its frame options). Written as the container's "comment" tag
// (MP4 ©cmt, WebM COMMENT, AVI INFO ICMT); a single render's tag is that of
// its parts joined, so the join stays byte for byte the single render.
#include <cstdint>
#include <optional>
#include <string>

namespace cgem::encode {

struct PartTag {
    std::int64_t first = 0;  // frame indices, inclusive
    std::int64_t last = 0;
    std::int64_t total = 0;  // frames in the whole clip
    std::string source;  // hex digits

    bool operator==(const PartTag& o) const {
        return first == o.first && last == o.last && total == o.total && source == o.source;
    }
};

// The metadata key it is stored under.
inline constexpr const char* kPartTagKey = "comment";

// "cgem frames 180-359 of 555, source 3fa29c0e1b2d4f5a".
std::string formatPartTag(const PartTag& tag);

// The tag, or nothing when the text is not one (another program's comment);
// a text that is one in form but impossible (last < first, beyond total) is
// nothing too.
std::optional<PartTag> parsePartTag(const std::string& text);

}  // namespace cgem::encode
