#include "build/gallery.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace cgem::build {

namespace {

// Text and attribute values: &, <, > and both quotes escaped.
std::string esc(const std::string& s) {
    std::string out;
    for (const char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += c;
        }
    }
    return out;
}

// Relative URLs: each path segment percent-encoded where it must be.
// A link to a file beside the page: always "./..." so no path can become
// a link to another host ("//host/x") or scheme ("javascript:x").
std::string url(const std::string& path) {
    static const char* hex = "0123456789ABCDEF";
    std::string out = "./";
    for (const char ch : path) {
        const auto c = static_cast<unsigned char>(ch);
        if (std::isalnum(c) || c == '/' || c == '.' || c == '-' || c == '_' || c == '~') {
            out += ch;
        } else {
            out += '%';
            out += hex[c >> 4];
            out += hex[c & 15];
        }
    }
    return esc(out);
}

std::string mimeOf(const std::string& path) {
    auto ends = [&](const char* ext) {
        const std::string e(ext);
        return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
    };
    if (ends(".webm")) return "video/webm";
    if (ends(".mp4")) return "video/mp4";
    if (ends(".avi")) return "video/x-msvideo";
    return "application/octet-stream";
}

std::string clock(double seconds) {
    const long long s = std::llround(seconds);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%lld:%02lld", s / 60, s % 60);
    return buf;
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

constexpr const char* kStyle = R"(
:root { color-scheme: light; --ink: #1d2330; --muted: #5b6475; --line: #d9dde5; --accent: #2456c9; }
* { box-sizing: border-box; }
body { margin: 0; font: 16px/1.5 system-ui, -apple-system, "Segoe UI", sans-serif; color: var(--ink); background: #f6f7f9; }
header { background: #fff; border-bottom: 1px solid var(--line); padding: 2rem 1.5rem 1.5rem; }
header h1 { margin: 0 0 .25rem; font-size: 1.8rem; }
header p { margin: 0; color: var(--muted); max-width: 60rem; }
nav { margin-top: .75rem; }
nav a { margin-right: 1rem; }
main { max-width: 1320px; margin: 0 auto; padding: 1rem 1.5rem 3rem; }
h2 { margin: 2rem 0 1rem; font-size: 1.35rem; border-bottom: 1px solid var(--line); padding-bottom: .3rem; }
.grid { display: grid; gap: 1.25rem; grid-template-columns: repeat(auto-fill, minmax(380px, 1fr)); }
figure { margin: 0; background: #fff; border: 1px solid var(--line); border-radius: 8px; overflow: hidden; }
figure video, figure img { display: block; width: 100%; height: auto; background: #fff; }
figcaption { padding: .75rem 1rem 1rem; }
figcaption h3 { margin: 0 0 .3rem; font-size: 1.05rem; display: flex; justify-content: space-between; gap: 1rem; }
.duration { color: var(--muted); font-weight: normal; font-variant-numeric: tabular-nums; }
figcaption p { margin: .25rem 0; color: var(--muted); font-size: .92rem; }
.downloads a { margin-right: .6rem; white-space: nowrap; }
a { color: var(--accent); }
.sheet img { max-width: 100%; }
)";

// The page's own behaviour (durations once known) and, with ?selftest, the
// check the Chromium test reads back.
constexpr const char* kScript = R"(
(function () {
  "use strict";
  var clock = function (s) { var r = Math.round(s); return Math.floor(r / 60) + ":" + String(r % 60).padStart(2, "0"); };
  document.querySelectorAll("video").forEach(function (v) {
    v.addEventListener("loadedmetadata", function () {
      var d = document.getElementById(v.id + "-duration");
      if (d && isFinite(v.duration)) d.textContent = clock(v.duration);
    });
  });
  if (location.search.indexOf("selftest") < 0) return;
  var report = { videos: [], sources: [], tracks: [], images: [], errors: [] };
  window.addEventListener("error", function (e) {
    var t = e.target;
    report.errors.push(t && t !== window ? "failed to load " + (t.src || t.currentSrc || t.tagName) : String(e.message));
  }, true);
  var waits = [];
  var settle = function (setup) {
    return new Promise(function (resolve) {
      var done = false;
      var finish = function (v) { if (!done) { done = true; resolve(v); } };
      setup(finish);
      setTimeout(function () { finish(null); }, 20000);
    });
  };
  document.querySelectorAll("video").forEach(function (v) {
    waits.push(settle(function (finish) {
      var result = function (ok) { return { id: v.id, ok: ok, duration: v.duration, expected: Number(v.dataset.duration), src: v.currentSrc }; };
      if (v.readyState >= 1) finish(result(true));
      v.addEventListener("loadedmetadata", function () { finish(result(true)); });
      var sources = v.querySelectorAll("source");
      if (sources.length) sources[sources.length - 1].addEventListener("error", function () { finish(result(false)); });
    }).then(function (r) { report.videos.push(r || { id: v.id, ok: false, timeout: true }); }));
    // Each source on its own too, not only the one the browser picked.
    v.querySelectorAll("source").forEach(function (s) {
      var probe = document.createElement("video");
      probe.preload = "metadata";
      waits.push(settle(function (finish) {
        probe.addEventListener("loadedmetadata", function () { finish({ id: v.id, ok: true, duration: probe.duration, expected: Number(v.dataset.duration), src: s.getAttribute("src"), type: s.type }); });
        probe.addEventListener("error", function () { finish({ id: v.id, ok: false, src: s.getAttribute("src"), type: s.type }); });
        probe.src = s.getAttribute("src");
      }).then(function (r) { report.sources.push(r || { id: v.id, ok: false, timeout: true, src: s.getAttribute("src") }); }));
    });
    v.querySelectorAll("track").forEach(function (t) {
      t.track.mode = "hidden";
      waits.push(settle(function (finish) {
        var result = function (ok) { return { id: v.id, ok: ok, cues: t.track.cues ? t.track.cues.length : 0, expected: Number(t.dataset.cues), src: t.getAttribute("src") }; };
        if (t.readyState === 2) finish(result(true));
        t.addEventListener("load", function () { finish(result(true)); });
        t.addEventListener("error", function () { finish(result(false)); });
      }).then(function (r) { report.tracks.push(r || { id: v.id, ok: false, timeout: true }); }));
    });
    if (v.getAttribute("poster")) {
      var p = new Image();
      waits.push(settle(function (finish) {
        p.onload = function () { finish({ src: v.getAttribute("poster"), ok: p.naturalWidth > 0, width: p.naturalWidth }); };
        p.onerror = function () { finish({ src: v.getAttribute("poster"), ok: false }); };
        p.src = v.getAttribute("poster");
      }).then(function (r) { report.images.push(r || { src: v.getAttribute("poster"), ok: false, timeout: true }); }));
    }
  });
  document.querySelectorAll("img").forEach(function (img) {
    waits.push(settle(function (finish) {
      var result = function () { return { src: img.getAttribute("src"), ok: img.complete && img.naturalWidth > 0, width: img.naturalWidth }; };
      if (img.complete) finish(result());
      img.addEventListener("load", function () { finish(result()); });
      img.addEventListener("error", function () { finish(result()); });
    }).then(function (r) { report.images.push(r); }));
  });
  Promise.all(waits).then(function () {
    var pre = document.getElementById("selftest");
    pre.textContent = JSON.stringify(report);
    pre.setAttribute("data-done", "1");
  });
})();
)";

}  // namespace

std::string titleFromName(const std::string& name) {
    std::string words;
    for (const char c : name) words += c == '-' || c == '_' ? ' ' : c;
    // "figure 4 decomposing v" -> "Figure 4: decomposing v"
    if (words.rfind("figure ", 0) == 0) {
        std::size_t end = 7;
        while (end < words.size() && std::isdigit(static_cast<unsigned char>(words[end]))) ++end;
        if (end > 7 && end < words.size()) words = words.substr(0, end) + ":" + words.substr(end);
    }
    if (!words.empty()) words[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(words[0])));
    return words;
}

namespace {

// One animation's tile: the video with its sources, captions and poster,
// then its title, duration, alt text and downloads.
std::string videoFigure(const GalleryVideo& v) {
    std::string h;
    h += "<figure id=\"" + esc(v.id) + "-figure\">\n";
    h += "<video id=\"" + esc(v.id) + "\" controls preload=\"metadata\" width=\"" + std::to_string(v.width) +
         "\" height=\"" + std::to_string(v.height) + "\" data-duration=\"" + number(v.durationSec) + "\"";
    if (!v.poster.empty()) h += " poster=\"" + url(v.poster) + "\"";
    if (!v.alt.empty()) h += " aria-describedby=\"" + esc(v.id) + "-alt\"";
    h += ">\n";
    for (const GalleryLink& s : v.sources)
        h += "<source src=\"" + url(s.path) + "\" type=\"" + mimeOf(s.path) + "\">\n";
    if (!v.captions.empty())
        h += "<track kind=\"captions\" src=\"" + url(v.captions) +
             "\" srclang=\"en\" label=\"English\" default data-cues=\"" + std::to_string(v.captionCount) + "\">\n";
    h += "</video>\n<figcaption>\n<h3>" + esc(v.title) + " <span class=\"duration\" id=\"" + esc(v.id) +
         "-duration\">" + clock(v.durationSec) + "</span></h3>\n";
    if (!v.alt.empty()) h += "<p id=\"" + esc(v.id) + "-alt\">" + esc(v.alt) + "</p>\n";
    if (!v.downloads.empty()) {
        h += "<p class=\"downloads\">Download:";
        for (const GalleryLink& d : v.downloads)
            h += " <a href=\"" + url(d.path) + "\" download>" + esc(d.label) + "</a>";
        h += "</p>\n";
    }
    h += "</figcaption>\n</figure>\n";
    return h;
}

}  // namespace

std::string galleryHtml(const Gallery& g) {
    std::string h;
    h += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
    h += "<link rel=\"icon\" href=\"data:,\">\n";  // else browsers ask for /favicon.ico
    h += "<title>" + esc(g.title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
    h += "<header>\n<h1>" + esc(g.title) + "</h1>\n";
    h += "<p>The lesson's animations and figures, rendered by cgem. Every video has captions; every picture says "
         "what it shows.</p>\n<nav>";
    if (!g.videos.empty()) h += "<a href=\"#animations\">Animations</a>";
    if (!g.figures.empty()) h += "<a href=\"#figures\">Figures</a>";
    if (!g.sheets.empty()) h += "<a href=\"#sheet\">Contact sheet</a>";
    h += "<a href=\"./manifest.json\">manifest.json</a></nav>\n";
    if (!g.sets.empty()) {
        h += "<p class=\"downloads\">Download sets:";
        for (const GalleryLink& d : g.sets) h += " <a href=\"" + url(d.path) + "\" download>" + esc(d.label) + "</a>";
        h += "</p>\n";
    }
    h += "</header>\n<main>\n";

    if (!g.videos.empty()) {
        h += "<section id=\"animations\">\n<h2>Animations</h2>\n<div class=\"grid\">\n";
        for (const GalleryVideo& v : g.videos) h += videoFigure(v);
        h += "</div>\n</section>\n";
    }
    auto images = [&](const char* id, const char* heading, const std::vector<GalleryImage>& list, const char* cls) {
        if (list.empty()) return;
        h += "<section id=\"" + std::string(id) + "\" class=\"" + cls + "\">\n<h2>" + heading +
             "</h2>\n<div class=\"grid\">\n";
        for (const GalleryImage& i : list) {
            h += "<figure id=\"" + esc(i.id) + "-figure\">\n<a href=\"" + url(i.path) + "\"><img src=\"" + url(i.path) +
                 "\" alt=\"" + esc(i.alt.empty() ? i.title : i.alt) + "\" width=\"" + std::to_string(i.width) +
                 "\" height=\"" + std::to_string(i.height) + "\"></a>\n<figcaption>\n<h3>" + esc(i.title) + "</h3>\n";
            if (!i.alt.empty()) h += "<p>" + esc(i.alt) + "</p>\n";
            h += "</figcaption>\n</figure>\n";
        }
        h += "</div>\n</section>\n";
    };
    images("figures", "Figures", g.figures, "figures");
    images("sheet", "Contact sheet", g.sheets, "sheet");
    h += "<pre id=\"selftest\" hidden></pre>\n</main>\n<script>" + std::string(kScript) +
         "</script>\n</body>\n</html>\n";
    return h;
}

}  // namespace cgem::build
