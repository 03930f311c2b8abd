#include "app/gallery_contents.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

namespace cgem::app {

namespace fs = std::filesystem;
using build::ManifestEntry;

namespace {

std::string downloadLabel(const std::string& codec, const std::string& path) {
    const std::string ext = fs::path(path).extension().string();
    if (codec == "h264") return "MP4 (H.264)";
    if (codec == "hevc") return "MP4 (HEVC)";
    if (codec == "vp9") return "WebM (VP9)";
    if (codec == "av1") return "WebM (AV1)";
    if (codec == "cinepak") return "AVI (Cinepak)";
    if (codec == "msmpeg4v3") return "AVI (Microsoft MPEG-4)";
    if (codec == "divx") return "AVI (DivX)";
    if (codec == "gif") return "GIF";
    return ext.empty() ? codec : ext.substr(1);
}

// One animation's tile from its scene's entries; false when none of its
// videos is one a browser plays (a GIF-only scene, say).
bool videoOf(const std::string& scene, const std::vector<const ManifestEntry*>& entries, const Course& course,
             const std::function<bool(const std::string&)>& exists, build::GalleryVideo& v) {
    v.id = fs::path(scene).stem().string();
    v.title = build::titleFromName(v.id);
    const ManifestEntry* first = nullptr;
    for (const char* ext : {".webm", ".mp4"})
        for (const ManifestEntry* e : entries)
            if (e->kind == "video" && fs::path(e->path).extension() == ext) {
                v.sources.push_back({"", e->path});
                if (!first) first = e;
            }
    for (const ManifestEntry* e : entries) {
        if (e->kind == "video") v.downloads.push_back({downloadLabel(e->codec, e->path), e->path});
        if (e->kind == "captions" && v.captions.empty())
            v.captions = e->path, v.captionCount = static_cast<int>(e->frames);
        if (e->kind == "poster") v.poster = e->path;
        if (!e->alt.empty()) v.alt = e->alt;
    }
    if (!first) return false;
    v.durationSec = first->durationSec;
    v.width = first->width;
    v.height = first->height;
    for (const Course::Folder& f : course.videoFolders) {
        const std::string path = f.folder + "/" + v.id + ".avi";
        if (exists(path)) v.downloads.push_back({f.label, path});
    }
    return true;
}

}  // namespace

Course lessonCourse() {
    Course c;
    c.title = "Rotation About an Arbitrary Axis";
    c.videoFolders = {{"cinepak", "Cinepak AVI"}, {"msmpeg4", "Microsoft MPEG-4 AVI"}, {"divx", "DivX AVI"}};
    c.sets = {{"MicrosoftMPEG4.zip", "Microsoft MPEG-4 set (zip)"}, {"DivxMPEG4.zip", "DivX MPEG-4 set (zip)"}};
    return c;
}

build::Gallery galleryOf(const build::Manifest& m, const Course& course,
                         const std::function<bool(const std::string&)>& exists) {
    build::Gallery g;
    g.title = course.title;
    std::map<std::string, std::vector<const ManifestEntry*>> byScene;  // sorted by scene path
    for (const ManifestEntry& e : m.outputs) {
        if (e.kind == "figure") {
            const std::string id = fs::path(e.scene).stem().string();
            g.figures.push_back({id, build::titleFromName(id), e.alt, e.path, e.width, e.height});
        } else if (e.kind == "sheet") {
            g.sheets.push_back(
                {"contact-sheet", "Every animation's middle frame and every figure",
                 "A grid of every animation's middle frame and every figure, each captioned with its scene's name",
                 e.path, e.width, e.height});
        } else if (!e.scene.empty()) {
            byScene[e.scene].push_back(&e);
        }
    }
    for (const auto& [scene, entries] : byScene) {
        build::GalleryVideo v;
        if (videoOf(scene, entries, course, exists, v)) g.videos.push_back(std::move(v));
    }
    for (const Course::Set& s : course.sets)
        if (exists(s.file)) g.sets.push_back({s.label, s.file});
    return g;
}

}  // namespace cgem::app
