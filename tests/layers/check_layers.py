#!/usr/bin/env python3
"""The layering, checked at the include level (the linker checks it at link time).

Each library of src/ may include the headers of the libraries below it that
it links (LIBRARIES, as CMakeLists.txt links them), and the third-party
headers it links privately stay inside it: no header another library
includes may reach FFmpeg, GL, OpenImageIO, Nettle, JSON, yaml-cpp or
FreeType, directly or through the library's own headers.

Usage: check_layers.py SOURCE_DIR [--draw]
  exit 0: clean; 1: each violation printed as FILE: includes HEADER (why).
  --draw: also print the libraries floor by floor, each with what it uses.
"""
import os
import re
import sys

# library: (libraries whose headers it may include, third-party headers it links privately).
# Each library is the folder of its name under src/.
LIBRARIES = {
    "core": (set(), set()),
    "math": ({"core"}, set()),
    "text": ({"core"}, {"freetype"}),
    "scene": ({"core", "math", "text"}, {"yaml"}),
    "render": ({"core", "math", "text"}, set()),
    "gl": ({"core", "math", "text", "render"}, {"gl"}),
    "encode": ({"core"}, {"ffmpeg"}),
    # The plugin's ABI (imageio/plugin_abi.hpp) is what the loader and the plugin share.
    "imageio": ({"core"}, set()),
    "imageio_plugin": ({"core", "imageio"}, {"oiio"}),
    "build": ({"core"}, {"nettle", "json"}),
    "sheet": ({"core", "text"}, set()),
    "lint": ({"core", "render", "text"}, set()),
    "app": ({"core", "math", "scene", "render", "gl", "text", "build", "encode"}, set()),
    "cli": ({"app", "core", "math", "scene", "render", "text", "lint"}, {"cli11"}),
    "cli_media": ({"cli", "app", "core", "math", "scene", "render", "gl", "text", "lint", "encode",
                   "imageio", "sheet", "build"}, {"cli11"}),
}

THIRD_PARTY = [("libavcodec/", "ffmpeg"), ("libavformat/", "ffmpeg"), ("libavutil/", "ffmpeg"),
               ("libswscale/", "ffmpeg"), ("GL/", "gl"), ("OpenImageIO/", "oiio"), ("nettle/", "nettle"),
               ("nlohmann/", "json"), ("yaml-cpp/", "yaml"), ("ft2build.h", "freetype"), ("freetype/", "freetype"),
               ("CLI/", "cli11")]

INCLUDE = re.compile(r'^\s*#\s*include\s+([<"])([^">]+)[">]', re.M)


def library_of(rel):
    """The library a path under src/ belongs to, or None (main.cpp, media_main.cpp)."""
    parts = rel.split("/")
    if len(parts) < 2:
        return None
    folder = parts[0]
    return folder if folder in LIBRARIES else None


def main():
    src = os.path.join(sys.argv[1], "src")
    draw = "--draw" in sys.argv
    includes = {}  # rel path -> [(header as written, its rel path under src/ or None, third party or None)]
    for folder, _, files in os.walk(src):
        for f in files:
            if not f.endswith((".cpp", ".hpp", ".inc")):
                continue
            path = os.path.join(folder, f)
            rel = os.path.relpath(path, src)
            with open(path, encoding="utf-8", errors="replace") as handle:
                text = handle.read()
            found = []
            for _, header in INCLUDE.findall(text):
                inside = header if os.path.exists(os.path.join(src, header)) else None
                party = next((p for prefix, p in THIRD_PARTY if header.startswith(prefix)), None)
                found.append((header, inside, party))
            includes[rel] = found

    problems = []
    for name in LIBRARIES:  # folders are the libraries
        if not os.path.isdir(os.path.join(src, name)):
            problems.append(f"src/{name}/: a library of check_layers.py's LIBRARIES with no folder")
    uses = {name: set() for name in LIBRARIES}
    for rel, found in sorted(includes.items()):
        lib = library_of(rel)
        if lib is None:
            if "/" in rel:  # a new folder: say which library it is and what it may use
                problems.append(f"src/{rel}: in no library of check_layers.py's LIBRARIES (add its folder)")
            continue
        allowed, private = LIBRARIES[lib]
        for header, inside, party in found:
            if inside:
                other = library_of(inside)
                if other and other != lib:
                    uses[lib].add(other)
                    if other not in allowed:
                        problems.append(f"src/{rel}: includes {header} ({lib} does not link {other})")
            elif party and party not in private and not (party == "glm"):
                problems.append(f"src/{rel}: includes <{header}> ({lib} does not link {party} itself)")

    # A header another library includes must not reach its library's private
    # third-party headers through the headers of its own library.
    def reaches(rel, lib, user, seen):
        for header, inside, party in includes.get(rel, []):
            if party and party in LIBRARIES[lib][1] and party not in LIBRARIES[user][1]:
                return [rel, header]
            if inside and library_of(inside) == lib and inside not in seen:
                seen.add(inside)
                chain = reaches(inside, lib, user, seen)
                if chain:
                    return [rel] + chain
        return None

    for rel, found in sorted(includes.items()):
        lib = library_of(rel)
        for header, inside, _ in found:
            other = library_of(inside) if inside else None
            if not other or other == lib or lib is None:
                continue
            chain = reaches(inside, other, lib, {inside})
            if chain:
                problems.append(f"src/{rel}: includes {header}, which reaches <{chain[-1]}> ("
                                + " -> ".join(chain[:-1]) + f"; {other} links it privately)")

    if draw:
        floors, placed = [], set()
        while len(placed) < len(LIBRARIES):
            floor = sorted(n for n in LIBRARIES if n not in placed and uses[n] <= placed)
            if not floor:
                floor = sorted(n for n in LIBRARIES if n not in placed)  # a cycle: print the rest together
            floors.append(floor)
            placed |= set(floor)
        for level, floor in enumerate(floors):
            print(f"floor {level}: " + "; ".join(f"{n} <- {', '.join(sorted(uses[n])) or '-'}" for n in floor))
    for p in sorted(set(problems)):
        print(p)
    if problems:
        print(f"check_layers: {len(set(problems))} includes break the layering (see tests/layers/check_layers.py)")
        return 1
    print(f"check_layers: {len(includes)} files, {len(LIBRARIES)} libraries, every include within the layering")
    return 0


if __name__ == "__main__":
    sys.exit(main())
