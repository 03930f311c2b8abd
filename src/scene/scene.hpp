#pragma once
// The scene description as plain data: what a scene file says, with where each
// part came from. No GL, no FFmpeg, no YAML types. Values and object
// properties are expressions, evaluated for each frame as a pure function of
// time by evaluate.hpp.
#include "core/draw_list.hpp"
#include "core/error.hpp"
#include "scene/objects/schema.hpp"
#include "scene/value.hpp"

#include <cmath>
#include <glm/glm.hpp>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cgem::scene {

enum class Easing { Linear, EaseIn, EaseOut, EaseInOut, Cubic, Hold };

// A keyframe of a scalar track. `easing` shapes the segment arriving at this key
// from the previous one.
struct Keyframe {
    double timeSec = 0;
    double value = 0;  // a number track's value
    glm::dvec3 vector{0};  // a vector track's value
    Easing easing = Easing::EaseInOut;
    SourceLoc loc;
};

struct Operation;

struct Expr {
    enum class Kind { Number, Vector, Matrix, Ref, Op, Track };
    Kind kind = Kind::Number;
    double number = 0;
    glm::dvec3 vector{0};
    glm::dmat3 matrix{1.0};  // Kind::Matrix: a literal, rows as written
    std::string ref;  // Kind::Ref: the named value
    const Operation* op = nullptr;  // Kind::Op: its row in the operation table (scene/operations.hpp)
    std::vector<Expr> args;  // Kind::Op operands, in the order of the row's operands
    std::vector<Keyframe> keys;  // Kind::Track, sorted by time
    bool vectorTrack = false;  // Kind::Track: keys hold vectors (positions; rotations animate an angle)
    SourceLoc loc;
};

// A constant, as the reader builds them for literals and defaults.
inline Expr constant(double v, const SourceLoc& loc = {}) {
    Expr e;
    e.kind = Expr::Kind::Number;
    e.number = v;
    e.loc = loc;
    return e;
}
inline Expr constant(const glm::dvec3& v, const SourceLoc& loc = {}) {
    Expr e;
    e.kind = Expr::Kind::Vector;
    e.vector = v;
    e.loc = loc;
    return e;
}

struct NamedValue {
    std::string name;
    Expr expr;
    ValueType type = ValueType::Scalar;  // inferred by the type check
    SourceLoc loc;
};

// Text with live ${...} fields: fields[i] is the expression of the i-th field.
struct TextDef {
    std::string markup;
    std::vector<Expr> fields;
    SourceLoc loc;
};

// One property as the scene file gives it; which member holds it follows the
// property's type in its kind's schema (scene/objects/schema.hpp).
struct PropertyDef {
    bool given = false;
    Expr expr;  // Number, Vector, Axis, Matrix
    std::vector<Expr> exprs;  // Vectors3
    std::vector<TextDef> texts;  // Text (one), Texts3 (three, or none)
    Fixed fixed;  // every other type
    SourceLoc loc;
};

// When an object is on screen: from `fromSec` to `untilSec`, faded in and out
// over `fadeSec`.
struct Timeline {
    bool given = false;
    double fromSec = 0;
    double untilSec = 0;
    bool untilEnd = true;
    double fadeSec = 0;
    SourceLoc loc;
};

// One drawable: its kind, the properties the kind's schema declares (by index),
// and what every kind has.
struct ObjectDef {
    const KindSpec* kind = nullptr;
    std::string id;  // optional, for ghosts, copies and messages
    std::vector<PropertyDef> props;  // one per kind->props entry
    Color color;
    std::vector<Keyframe> colorKeys;  // a colour track (rgb in `vector`); empty: `color` throughout
    Expr opacity;  // Kind::Number with the kind's default unless given
    Timeline show;
    std::vector<ObjectDef> children;  // a group's objects
    SourceLoc loc;

    template <class T>
    const PropertyDef& operator[](Prop<T> p) const {
        return props[p.index];
    }
    template <class T>
    bool given(Prop<T> p) const {
        return props[p.index].given;
    }
};

// One camera view, as the scene describes it; its expressions are evaluated at
// the frame's time, so a view can itself move.
struct ViewDef {
    enum class Kind { Orbit, LookAlong, LookAt };
    Kind kind = Kind::Orbit;
    Expr azimuthRad;  // orbit: about the pole, from the reference direction
    Expr elevationRad;  // orbit: above the plane perpendicular to the pole
    Expr about;  // orbit: the pole (z unless given)
    bool aboutGiven = false;
    Expr along;  // look along: the axis seen end-on, pointing at the viewer
    Expr right;  // look along: this vector's perpendicular part points right
    Expr eye;  // look at: where the camera is...
    Expr up;  // ...and which way is up (z unless given)
    Expr distance;  // orbit, look along: from the target
    Expr target;  // vector
    SourceLoc loc;
};

// The camera at keyed times; between keys the orientation moves by slerp
// (never through Euler angles), distance and target by eased interpolation.
struct CameraKey {
    double timeSec = 0;
    ViewDef view;
    Easing easing = Easing::EaseInOut;  // shapes the move arriving at this key
    bool level = false;  // the move arriving here keeps the horizon level (no roll)
    SourceLoc loc;
};

struct CameraDef {
    std::vector<CameraKey> keys;  // at least one, sorted by time
    Expr fovYRad;  // vertical field of view
};

struct Settings {
    int width = 1280;
    int height = 720;
    int fps = 30;
    double durationSec = 1.0;
    Color background{1, 1, 1};
    std::string theme = "light";
    // Where `cgem render` writes when no -o is given (CODEC:PATH allowed),
    // relative to the current directory like -o.
    std::vector<std::string> outputs;
};

// A timed line of text for the video's captions (WebVTT beside the video, a
// subtitle track inside MP4 and WebM). ${...} fields take their values at the
// caption's start.
struct Caption {
    double startSec = 0;
    double endSec = 0;
    TextDef text;  // plain text with ${...} fields (no label markup)
};

struct Scene {
    std::string file;  // the file it came from, for messages
    Settings settings;
    std::vector<Caption> captions;  // in time order, not overlapping
    // What the picture shows, for readers who cannot see it (a figure's alt
    // text in the gallery page and the manifest); empty when not given.
    std::string alt;
    std::vector<NamedValue> values;  // in dependency order (the loader sorts them)
    std::vector<ObjectDef> objects;
    CameraDef camera;
};

// Every expression the camera uses, for checks that walk all expressions.
inline std::vector<const Expr*> cameraExprs(const CameraDef& c) {
    std::vector<const Expr*> out{&c.fovYRad};
    for (const CameraKey& k : c.keys)
        for (const Expr* e : {&k.view.azimuthRad, &k.view.elevationRad, &k.view.about, &k.view.along, &k.view.right,
                              &k.view.eye, &k.view.up, &k.view.distance, &k.view.target})
            out.push_back(e);
    return out;
}

// A value name: letters, digits and _, not starting with a digit.
inline bool isIdentifier(const std::string& s) {
    if (s.empty() || (s[0] >= '0' && s[0] <= '9')) return false;
    return s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") == std::string::npos;
}

// Whether any object draws text (fonts are loaded only then).
bool usesLabels(const Scene& scene);

// Number of frames in the scene: frames sit at t = i / fps for i in [0, count).
// At least one, so even a very short scene makes a valid video.
inline long long frameCount(const Settings& s) {
    const long long n = std::llround(s.durationSec * s.fps);
    return n > 0 ? n : 1;
}

}  // namespace cgem::scene
