// What the gallery shows of a manifest: the course's title, one tile per
// animation scene (WebM then MP4 to play, every video to download, its
// captions and poster), the course's extra downloads where they exist, the
// figures and the sheet.
#include "app/gallery_contents.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace cgem;

namespace {

build::ManifestEntry entry(const std::string& path, const std::string& scene, const std::string& kind,
                           const std::string& codec) {
    build::ManifestEntry e;
    e.path = path;
    e.scene = scene;
    e.kind = kind;
    e.codec = codec;
    e.width = 64, e.height = 48, e.durationSec = 2;
    return e;
}

build::Manifest manifest() {
    build::Manifest m;
    m.outputs = {entry("b-turn.mp4", "../scenes/b-turn.yaml", "video", "h264"),
                 entry("b-turn.webm", "../scenes/b-turn.yaml", "video", "vp9"),
                 entry("b-turn.vtt", "../scenes/b-turn.yaml", "captions", "webvtt"),
                 entry("posters/b-turn.png", "../scenes/b-turn.yaml", "poster", "png"),
                 entry("a-spin.gif", "../scenes/a-spin.yaml", "video", "gif"),
                 entry("a-axis.mp4", "../scenes/a-axis.yaml", "video", "h264"),
                 entry("figures/figure-2-plane.png", "../scenes/figure-2-plane.yaml", "figure", "png"),
                 entry("contact-sheet.png", "", "sheet", "png")};
    m.outputs[2].frames = 3;
    m.outputs[0].alt = "An arrow turns.";
    return m;
}

app::Course course() {
    app::Course c;
    c.title = "A Course";
    c.videoFolders = {{"cinepak", "Cinepak AVI"}};
    c.sets = {{"all.zip", "Everything (zip)"}, {"none.zip", "Nothing"}};
    return c;
}

TEST(GalleryContents, OneTilePerAnimationWithTheCoursesDownloads) {
    const std::set<std::string> there = {"cinepak/b-turn.avi", "all.zip"};
    const build::Gallery g =
        app::galleryOf(manifest(), course(), [&](const std::string& p) { return there.count(p) > 0; });
    EXPECT_EQ(g.title, "A Course");
    ASSERT_EQ(g.videos.size(), 2u);  // a-spin has only a GIF: no tile
    EXPECT_EQ(g.videos[0].id, "a-axis");
    const build::GalleryVideo& v = g.videos[1];
    EXPECT_EQ(v.id, "b-turn");
    EXPECT_EQ(v.title, "B turn");
    ASSERT_EQ(v.sources.size(), 2u);
    EXPECT_EQ(v.sources[0].path, "b-turn.webm");  // WebM first, then MP4
    EXPECT_EQ(v.sources[1].path, "b-turn.mp4");
    EXPECT_EQ(v.captions, "b-turn.vtt");
    EXPECT_EQ(v.captionCount, 3);
    EXPECT_EQ(v.poster, "posters/b-turn.png");
    EXPECT_EQ(v.alt, "An arrow turns.");
    std::vector<std::string> downloads;
    for (const build::GalleryLink& d : v.downloads) downloads.push_back(d.label + "=" + d.path);
    EXPECT_EQ(downloads, (std::vector<std::string>{"MP4 (H.264)=b-turn.mp4", "WebM (VP9)=b-turn.webm",
                                                   "Cinepak AVI=cinepak/b-turn.avi"}));
    EXPECT_EQ(g.videos[0].downloads.size(), 1u);  // no cinepak/a-axis.avi
    ASSERT_EQ(g.figures.size(), 1u);
    EXPECT_EQ(g.figures[0].title, "Figure 2: plane");
    EXPECT_EQ(g.sheets.size(), 1u);
    ASSERT_EQ(g.sets.size(), 1u);  // none.zip is not there
    EXPECT_EQ(g.sets[0].path, "all.zip");
}

}  // namespace
