#pragma once
// Reading a scene file's YAML into the Scene model. One reader, its jobs in
// separate files: reader.cpp (positions, errors, keys, plain numbers),
// colors.cpp, expressions.cpp, settings.cpp, camera.cpp, objects.cpp and
// read_scene.cpp (the top level). It collects every error, reports them
// together, and never evaluates anything.
#include "core/diagnostics.hpp"
#include "scene/scene.hpp"

#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace cgem::scene::yaml {

class SceneReader {
public:
    SceneReader(std::string file, const WarningSink& warn) : file_(std::move(file)), warn_(warn) {}
    Scene read(const std::string& text);

private:
    // reader.cpp
    SourceLoc locOf(const YAML::Mark& m) const;
    SourceLoc locOf(const YAML::Node& n) const { return locOf(n.Mark()); }
    void error(const SourceLoc& loc, const std::string& msg);
    void error(const YAML::Node& n, const std::string& msg);
    void warning(const SourceLoc& loc, const std::string& msg);
    bool reportIfEmpty(const YAML::Node& key, const YAML::Node& value, const std::string& what);
    void finish();
    void checkKeys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& where);
    bool readInt(const YAML::Node& n, int& out);
    bool readNumber(const YAML::Node& n, double& out);
    bool readBool(const YAML::Node& n, bool& out, const std::string& what);
    void checkIndentation(const std::string& text);

    // colors.cpp
    void readColors(const YAML::Node& n);
    Color readColor(const YAML::Node& n);
    void readObjectColor(const YAML::Node& n, ObjectDef& obj);

    // expressions.cpp
    Expr readExpr(const YAML::Node& n);
    const Operation* operationOf(const YAML::Node& n);
    Expr readOp(const YAML::Node& n);
    Expr readTrack(const YAML::Node& n);
    Easing readEasing(const YAML::Node& n);
    TextDef readText(const YAML::Node& n);  // label markup with ${...} fields
    TextDef readPlainText(const YAML::Node& n);  // ${...} fields only (captions)
    void noteKeyTime(double t, const SourceLoc& loc, const char* what);

    // settings.cpp
    void readSettings(const YAML::Node& n, Settings& s);
    void readOutputs(const YAML::Node& out, Settings& s);

    // camera.cpp
    bool readView(const YAML::Node& node, ViewDef& view, const YAML::Node& where);
    void readCamera(const YAML::Node& n, CameraDef& cam);
    void readCameraKey(const YAML::Node& k, CameraDef& cam);

    // objects.cpp
    void readObjects(const YAML::Node& n, std::vector<ObjectDef>& into, const Settings& settings);
    bool readCommonProperty(const std::string& key, const YAML::Node& keyNode, const YAML::Node& value,
                            const KindSpec& kind, ObjectDef& obj);
    void readFixed(const PropSpec& spec, const YAML::Node& value, PropertyDef& out);
    void readObjectProperties(const YAML::Node& body, const KindSpec& kind, ObjectDef& obj, const Settings& settings);
    void readProperty(const PropSpec& spec, const YAML::Node& value, PropertyDef& out, const Settings& settings,
                      ObjectDef& obj);
    void readTimeline(const YAML::Node& n, Timeline& show);
    void checkObjects(const Scene& scene);

    // values, captions and alt text (read_scene.cpp)
    void readValues(const YAML::Node& n, Scene& scene);
    void readCaptions(const YAML::Node& n, Scene& scene);
    void warnPastEnd(const Scene& scene);

    std::string file_;
    const WarningSink& warn_;
    std::vector<std::string> errors_;
    std::set<std::pair<int, int>> emptyValuesReported_;
    std::map<std::string, Color> sceneColors_;
    struct KeyTime {
        double t;
        SourceLoc loc;
        const char* what;
    };
    std::vector<KeyTime> keyTimes_;  // every keyframe time, checked against the duration
};

}  // namespace cgem::scene::yaml
