#pragma once
// What the gallery page shows, from the manifest a build wrote: per animation
// scene its videos (WebM, then MP4, to play), captions, poster and downloads,
// with the course's extra download folders where they exist; the figures;
// the contact sheet; the course's download sets.
#include "build/gallery.hpp"
#include "build/manifest.hpp"

#include <functional>
#include <string>
#include <vector>

namespace cgem::app {

// What a course says around its scenes' media. Today the lesson's facts
// (lessonCourse); the course file of issue #24 (scenes/course.yaml) is meant
// to fill this in instead.
struct Course {
    std::string title;
    struct Folder {
        std::string folder;  // FOLDER/NAME.avi beside each video, where it exists
        std::string label;
    };
    std::vector<Folder> videoFolders;
    struct Set {
        std::string file;  // a whole download set (a zip), where it exists
        std::string label;
    };
    std::vector<Set> sets;
};

// "Rotation About an Arbitrary Axis", and the AVI sets scripts/render-avi-sets.sh makes.
Course lessonCourse();

// `exists` says whether a path relative to the page's folder is there.
build::Gallery galleryOf(const build::Manifest& manifest, const Course& course,
                         const std::function<bool(const std::string&)>& exists);

}  // namespace cgem::app
