#include "core/limits.hpp"
#include "scene/yaml/reader.hpp"

namespace cgem::scene::yaml {

namespace {

// Defaults: an oblique view of the origin from the +x, -y side, above.
ViewDef defaultView() {
    ViewDef v;
    v.azimuthRad = constant(-55.0 * kRadPerDeg);
    v.elevationRad = constant(25.0 * kRadPerDeg);
    v.about = constant(glm::dvec3(0, 0, 1));
    v.distance = constant(7.0);
    v.target = constant(glm::dvec3(0));
    v.along = constant(glm::dvec3(0, 0, 1));
    v.right = constant(glm::dvec3(1, 0, 0));
    v.eye = constant(glm::dvec3(6, 4, 3));
    v.up = constant(glm::dvec3(0, 0, 1));
    return v;
}

}  // namespace

// `orbit: {...}`, `look_along: {...}` or `eye: ..., target: ..., up: ...` inside
// `node` (one of them). Returns false if none is there.
bool SceneReader::readView(const YAML::Node& node, ViewDef& view, const YAML::Node& where) {
    view = defaultView();
    view.loc = locOf(where);
    const YAML::Node o = node["orbit"], l = node["look_along"], eye = node["eye"];
    if (int(bool(o)) + int(bool(l)) + int(bool(eye)) > 1) {
        error(where, "a camera view is one of orbit, look_along or eye/target/up");
        return false;
    }
    if (!eye && (node["up"] || (node["target"] && (o || l)))) {
        error(node["up"] ? node["up"] : node["target"],
              "target and up belong to an eye/target/up view (orbit and look_along take their own target)");
    }
    if (o) {
        if (!o.IsMap()) {
            error(o, "orbit must be a mapping with azimuth, elevation, distance, target (and about)");
            return false;
        }
        checkKeys(o, {"azimuth", "elevation", "distance", "target", "about"}, "camera orbit");
        view.kind = ViewDef::Kind::Orbit;
        if (o["azimuth"]) view.azimuthRad = readExpr(o["azimuth"]);
        if (o["elevation"]) view.elevationRad = readExpr(o["elevation"]);
        if (o["distance"]) view.distance = readExpr(o["distance"]);
        if (o["target"]) view.target = readExpr(o["target"]);
        if (o["about"]) view.about = readExpr(o["about"]), view.aboutGiven = true;
        return true;
    }
    if (l) {
        if (!l.IsMap() || !l["axis"]) {
            error(l, "look_along must be a mapping with axis (seen end-on), and optionally right, distance, target");
            return false;
        }
        checkKeys(l, {"axis", "right", "distance", "target"}, "camera look_along");
        view.kind = ViewDef::Kind::LookAlong;
        view.along = readExpr(l["axis"]);
        if (l["right"]) view.right = readExpr(l["right"]);
        if (l["distance"]) view.distance = readExpr(l["distance"]);
        if (l["target"]) view.target = readExpr(l["target"]);
        return true;
    }
    if (eye) {
        view.kind = ViewDef::Kind::LookAt;
        view.eye = readExpr(eye);
        if (node["target"]) view.target = readExpr(node["target"]);
        if (node["up"]) view.up = readExpr(node["up"]);
        return true;
    }
    return false;
}

// One of camera.keys, appended to cam.keys unless it is not a mapping.
void SceneReader::readCameraKey(const YAML::Node& k, CameraDef& cam) {
    CameraKey key;
    key.loc = locOf(k);
    if (!k.IsMap())
        return error(k, "a camera key is a mapping {time: T, orbit: {...}, look_along: {...} or eye: ..., easing: E}");
    checkKeys(k, {"time", "orbit", "look_along", "eye", "target", "up", "easing", "level"}, "camera key");
    if (!k["time"] || !readNumber(k["time"], key.timeSec) || key.timeSec < 0)
        error(k["time"] ? k["time"] : k, "a camera key needs time: seconds >= 0");
    else
        noteKeyTime(key.timeSec, locOf(k["time"]), "camera key");
    if (!readView(k, key.view, k) && !(k["orbit"] || k["look_along"] || k["eye"]))
        error(k, "a camera key needs a view: orbit: {...}, look_along: {...} or eye: [x, y, z]");
    if (k["easing"]) key.easing = readEasing(k["easing"]);
    if (k["level"]) readBool(k["level"], key.level, "level");
    if (!cam.keys.empty() && key.timeSec <= cam.keys.back().timeSec)
        error(k, "camera keys must be in increasing time order");
    cam.keys.push_back(key);
}

void SceneReader::readCamera(const YAML::Node& n, CameraDef& cam) {
    cam.fovYRad = constant(30.0 * kRadPerDeg);
    CameraKey single;
    single.view = defaultView();
    if (!n) {
        cam.keys.push_back(single);
        return;
    }
    if (!n.IsMap()) {
        cam.keys.push_back(single);
        return error(n, "camera must be a mapping, e.g. camera: {orbit: {azimuth: -55deg, elevation: 25deg}}");
    }
    checkKeys(n, {"orbit", "look_along", "eye", "target", "up", "keys", "fov"}, "camera");
    if (n["fov"]) cam.fovYRad = readExpr(n["fov"]);
    if (const YAML::Node keys = n["keys"]) {
        if (n["orbit"] || n["look_along"] || n["eye"])
            error(keys, "give either one view (orbit, look_along or eye) or keys, not both");
        if (!keys.IsSequence() || keys.size() == 0) {
            cam.keys.push_back(single);
            return error(keys, "camera keys is a list of {time: T, orbit: {...}} or {time: T, look_along: {...}}");
        }
        for (const auto& k : keys) readCameraKey(k, cam);
        return;
    }
    if (!readView(n, single.view, n) && n["target"] && !n["up"])
        error(n["target"], "target and up go with eye: camera: {eye: [x, y, z], target: ...}");
    cam.keys.push_back(single);
}

}  // namespace cgem::scene::yaml
