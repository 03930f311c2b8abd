#pragma once
// Shapes as the 2D layout sees them: the centre lines of arrows, lines, points
// and arcs, projected and sampled about every 2 pixels. Label placement steers
// text clear of them; the layout lint checks text against them. Surfaces
// (cones, disks, planes, boxes) are translucent backdrops text may sit on, so
// they are left out.
#include "core/draw_list.hpp"

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

namespace cgem::render {

struct ScreenStroke {
    const char* name;  // "arrow", "line", "point", "arc"
    std::size_t index;  // into frame.primitives
    std::vector<glm::dvec3> points;  // the centre line, world space
    double radius;  // world units
    double opacity;
    const ArrowPrim* arrow = nullptr;  // set for arrows (the end-on check reads it)
    std::vector<glm::dvec2> samples;  // the visible centre line on a width x height screen
};

// The strokes of `frame` at least `minOpacity` opaque. At most `maxSamples`
// screen samples in all: past that, later strokes get none (a frame that
// large is beyond what layout can help with, and the work stays bounded).
std::vector<ScreenStroke> screenStrokes(const DrawList& frame, int width, int height, double minOpacity,
                                        std::size_t maxSamples = std::size_t(1) << 21);

// Does a label name this stroke? Its anchor is one of the stroke's ends (an
// arrow's tip, an axis' end) or lies on a straight stroke (a side's middle).
bool labelNames(const LabelPrim& label, const ScreenStroke& stroke);

}  // namespace cgem::render
