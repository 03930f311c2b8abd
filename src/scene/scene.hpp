#pragma once
// The scene description as plain data: what a scene file says, with where each
// part came from. No GL, no FFmpeg, no YAML types. Values and object
// properties are expressions, evaluated for each frame as a pure function of
// time by evaluate.hpp.
#include "core/draw_list.hpp"
#include "core/error.hpp"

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
    double value = 0;         // a number track's value
    glm::dvec3 vector{0};     // a vector track's value
    Easing easing = Easing::EaseInOut;
    SourceLoc loc;
};

// Operations that build a value from other values, computed every frame by the
// math core (never baked at load time).
enum class Op {
    Normalize,      // normalize(v)
    Parallel,       // (a.v) a             args: v, unit axis
    Perpendicular,  // v - (a.v) a         args: v, unit axis
    Rotate,         // R(a, angle) v       args: v, unit axis, angle
    Cross,          // u x v
    Dot,            // u . v
    Add,            // u + v (+ ...)
    Subtract,       // u - v
    Scale,          // s v                 args: v, s
    Length,         // |v|
    AngleBetween,   // angle between u and v, radians
    Divide,         // v / s (or s / t)       args: value, divisor
    FormulaUnnormalized,  // (c I + (1-c) b b^T + s [b]x) v with b as given: the handout's
                          // warning made visible; args: v, axis, angle
    Cos,            // cos(angle)
    Sin,            // sin(angle)
};

enum class ValueType { Scalar, Vector, Matrix };

struct Expr {
    enum class Kind { Number, Vector, Ref, Op, Track };
    Kind kind = Kind::Number;
    double number = 0;
    glm::dvec3 vector{0};
    std::string ref;            // Kind::Ref: the named value
    Op op = Op::Add;            // Kind::Op
    std::vector<Expr> args;     // Kind::Op operands, in the order listed in Op
    std::vector<Keyframe> keys; // Kind::Track, sorted by time
    bool vectorTrack = false;   // Kind::Track: keys hold vectors (positions; rotations animate an angle)
    SourceLoc loc;
};

struct NamedValue {
    std::string name;
    Expr expr;
    ValueType type = ValueType::Scalar;  // inferred by the loader
    SourceLoc loc;
};

enum class ObjectKind { Arrow, Line, Cone, Arc, Disk, Point, Axes, Label, Text, Matrix, Angle, Ghost, Box };

// One drawable. `props` holds every numeric or vector property by its key in
// the scene file; which keys a kind takes is fixed by the loader.
struct ObjectDef {
    ObjectKind kind = ObjectKind::Arrow;
    std::string id;  // optional, for error messages and later references
    std::map<std::string, Expr> props;
    Color color;
    std::vector<Keyframe> colorKeys;  // a colour track (rgb in `vector`); empty: `color` throughout
    bool dashed = false;
    std::string text;             // label markup: a label's text, or an arrow's tip label
    glm::dvec2 offsetPx{0, 0};    // label: shift on screen, pixels at 720 rows (x right, y down)
    std::vector<std::string> axisLabels;  // axes: markup for the x, y, z tips (empty: none)
    std::array<bool, 3> axesShown{true, true, true};  // axes: which of x, y, z to draw
    // Screen-space text and matrices: position in pixels at 720 rows from the
    // top-left (negative: from the right/bottom), and which point of the box sits there.
    glm::dvec2 positionPx{40, 40};
    HAlign halign = HAlign::Left;
    VAlign valign = VAlign::Top;
    std::vector<Color> columnColors;  // matrix: one colour per column (empty: the object's colour)
    int decimals = 3;                 // matrix entries and ${value} fields
    int head = -1;                    // angle: arrowhead at the end (-1: the kind's default)
    std::string ghostOf;              // ghost: the id of the object it copies...
    double ghostTimeSec = 0;          // ...as that object was at this time
    SourceLoc ghostTimeLoc;
    SourceLoc loc;
};

// One camera view, as the scene describes it; its expressions are evaluated at
// the frame's time, so a view can itself move.
struct ViewDef {
    enum class Kind { Orbit, LookAlong };
    Kind kind = Kind::Orbit;
    Expr azimuthRad;    // orbit: about +z, from +x
    Expr elevationRad;  // orbit: above the xy plane
    Expr along;         // look along: the axis seen end-on, pointing at the viewer
    Expr right;         // look along: this vector's perpendicular part points right
    Expr distance;      // from the target
    Expr target;        // vector
    SourceLoc loc;
};

// The camera at keyed times; between keys the orientation moves by slerp
// (never through Euler angles), distance and target by eased interpolation.
struct CameraKey {
    double timeSec = 0;
    ViewDef view;
    Easing easing = Easing::EaseInOut;  // shapes the move arriving at this key
    SourceLoc loc;
};

struct CameraDef {
    std::vector<CameraKey> keys;  // at least one, sorted by time
    Expr fovYRad;                 // vertical field of view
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

struct Scene {
    std::string file;  // the file it came from, for messages
    Settings settings;
    std::vector<NamedValue> values;  // in dependency order (the loader sorts them)
    std::vector<ObjectDef> objects;
    CameraDef camera;
};

// Every expression the camera uses, for checks that walk all expressions.
inline std::vector<const Expr*> cameraExprs(const CameraDef& c) {
    std::vector<const Expr*> out{&c.fovYRad};
    for (const CameraKey& k : c.keys)
        for (const Expr* e : {&k.view.azimuthRad, &k.view.elevationRad, &k.view.along, &k.view.right, &k.view.distance,
                              &k.view.target})
            out.push_back(e);
    return out;
}

// A value name: letters, digits and _, not starting with a digit.
inline bool isIdentifier(const std::string& s) {
    if (s.empty() || (s[0] >= '0' && s[0] <= '9')) return false;
    return s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") == std::string::npos;
}

inline bool usesLabels(const Scene& scene) {
    for (const ObjectDef& o : scene.objects)
        if (!o.text.empty() || !o.axisLabels.empty() || o.kind == ObjectKind::Matrix) return true;
    return false;
}

// Number of frames in the scene: frames sit at t = i / fps for i in [0, count).
// At least one, so even a very short scene makes a valid video.
inline long long frameCount(const Settings& s) {
    const auto n = static_cast<long long>(s.durationSec * s.fps + 0.5);
    return n > 0 ? n : 1;
}

}  // namespace cgem::scene
