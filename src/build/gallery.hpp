#pragma once
// out/index.html: the lesson's media as a static page, like a handout's web
// page: each animation as an HTML5 <video> (poster, captions track, download
// links), each figure with its alt text, the contact sheet. Self-contained:
// inline CSS and script, every link relative, no external requests.
#include <string>
#include <utility>
#include <vector>

namespace cgem::build {

struct GalleryLink {
    std::string label;  // "MP4", "Cinepak AVI"
    std::string path;  // relative to the page
};

struct GalleryVideo {
    std::string id;  // the scene's name, unique on the page
    std::string title;
    std::string alt;
    std::vector<GalleryLink> sources;  // played in this order (label unused); type from the extension
    std::string poster;  // "" for none
    std::string captions;  // WebVTT, "" for none
    int captionCount = 0;  // its cues, for the self-test
    double durationSec = 0;
    int width = 0, height = 0;
    std::vector<GalleryLink> downloads;
};

struct GalleryImage {
    std::string id;
    std::string title;
    std::string alt;
    std::string path;
    int width = 0, height = 0;
};

struct Gallery {
    std::string title;
    std::vector<GalleryVideo> videos;
    std::vector<GalleryImage> figures;
    std::vector<GalleryImage> sheets;  // the contact sheet
    std::vector<GalleryLink> sets;  // whole download sets (the AVI zips), where they exist
};

// The page. With "?selftest" in its URL it also checks itself once loaded:
// every video's metadata (duration against data-duration), every captions
// track (parsed, cue count), every image (decoded), and writes the result as
// JSON into <pre id="selftest"> (what the Chromium test reads).
std::string galleryHtml(const Gallery& gallery);

// "cone-sweep" -> "Cone sweep", "figure-4-decomposing-v" -> "Figure 4: decomposing v".
std::string titleFromName(const std::string& name);

}  // namespace cgem::build
