#include "core/suggestions.hpp"
#include "scene/numbers.hpp"
#include "scene/operations.hpp"
#include "scene/text_template.hpp"
#include "scene/yaml/reader.hpp"
#include "text/markup.hpp"

namespace cgem::scene::yaml {

void SceneReader::noteKeyTime(double t, const SourceLoc& loc, const char* what) { keyTimes_.push_back({t, loc, what}); }

Expr SceneReader::readExpr(const YAML::Node& n) {
    Expr e;
    e.loc = locOf(n);
    if (n.IsScalar()) {
        double v;
        if (parseNumber(n.Scalar(), v)) return constant(v, e.loc);
        const std::string& s = n.Scalar();
        if (isIdentifier(s)) {
            e.kind = Expr::Kind::Ref;
            e.ref = s;
            return e;
        }
        error(n,
              "expected a number (e.g. 1.5, 90deg, 2pi/3), a vector [x, y, z], a value name, or an operation; got '" +
                  s + "'");
        return e;
    }
    if (n.IsSequence()) {
        // [x, y, z] is a vector; [[..], [..], [..]] a matrix, written by rows.
        if (n.size() > 0 && n[0].IsSequence()) {
            e.kind = Expr::Kind::Matrix;
            if (n.size() != 3) {
                error(n, "a matrix is three rows of three numbers [[a, b, c], [d, e, f], [g, h, i]], got " +
                             std::to_string(n.size()) + " rows");
                return e;
            }
            for (int r = 0; r < 3; ++r) {
                if (!n[r].IsSequence() || n[r].size() != 3) {
                    error(n[r], "a matrix is three rows of three numbers [[a, b, c], [d, e, f], [g, h, i]]");
                    continue;
                }
                for (int c = 0; c < 3; ++c) {
                    double v = 0;
                    if (!readNumber(n[r][c], v)) error(n[r][c], "matrix entry must be a number");
                    e.matrix[c][r] = v;
                }
            }
            return e;
        }
        e.kind = Expr::Kind::Vector;
        if (n.size() != 3) {
            error(n, "a vector needs exactly 3 numbers [x, y, z], got " + std::to_string(n.size()));
            return e;
        }
        for (int i = 0; i < 3; ++i)
            if (!readNumber(n[i], e.vector[i])) error(n[i], "vector component must be a number");
        return e;
    }
    if (n.IsMap()) return readOp(n);
    error(n, "expected a value");
    return e;
}

// The row of the table a mapping's one operation key names; null (with the
// error said) for none or two.
const Operation* SceneReader::operationOf(const YAML::Node& n) {
    const Operation* op = nullptr;
    for (auto it = n.begin(); it != n.end(); ++it) {
        const Operation* candidate = findOperation(it->first.Scalar());
        if (!candidate) continue;
        if (op) {
            error(n, std::string("an operation has one operation key; found both '") + op->key + "' and '" +
                         candidate->key + "'");
            return nullptr;
        }
        op = candidate;
    }
    if (!op) {
        std::vector<std::string> names{"track"};
        for (const Operation& o : operations()) names.push_back(o.key);
        std::string list;
        for (const auto& s : names) list += (list.empty() ? "" : ", ") + s;
        const std::string first = n.size() > 0 ? n.begin()->first.Scalar() : "";
        error(n, "unknown operation" + (first.empty() ? "" : " '" + first + "'" + didYouMean(first, names)) +
                     " (expected one of: " + list + ")");
    }
    return op;
}

// An operation is a mapping with exactly one key naming a row of the table.
Expr SceneReader::readOp(const YAML::Node& n) {
    Expr e;
    e.kind = Expr::Kind::Op;
    e.loc = locOf(n);
    if (n["track"]) return readTrack(n);
    const Operation* op = operationOf(n);
    if (!op) return e;
    e.op = op;
    const YAML::Node main = n[op->key];
    const std::string name = std::string("'") + op->key + "'";
    if (op->form == OperandForm::Fields) {
        checkKeys(n, {op->key}, name + " operation");
        std::vector<std::string> fields;
        for (const OperandSpec& s : op->operands) fields.push_back(s.key);
        if (!main.IsMap()) {
            error(main, name + " takes a mapping, e.g. " + op->syntax);
            return e;
        }
        checkKeys(main, fields, name + " operation");
        for (const OperandSpec& s : op->operands) {
            if (!main[s.key]) {
                error(main, name + " needs '" + s.key + "'");
                e.args.push_back(Expr{});
            } else {
                e.args.push_back(readExpr(main[s.key]));
            }
        }
        return e;
    }
    std::vector<std::string> allowed{op->key};
    for (size_t i = 1; i < op->operands.size(); ++i) allowed.push_back(op->operands[i].key);
    checkKeys(n, allowed, name + " operation");
    if (op->form == OperandForm::List) {
        if (!main.IsSequence() || main.size() < op->minItems || main.size() > op->maxItems) {
            const std::string count = op->minItems == op->maxItems
                                          ? std::to_string(op->minItems)
                                          : std::to_string(op->minItems) + " to " + std::to_string(op->maxItems);
            error(main, name + " takes a list of " + count + " operands, e.g. " + op->syntax);
            return e;
        }
        for (const auto& item : main) e.args.push_back(readExpr(item));
    } else {
        e.args.push_back(readExpr(main));
    }
    for (size_t i = 1; i < op->operands.size(); ++i) {
        const char* key = op->operands[i].key;
        if (!n[key]) {
            error(n, name + " needs '" + key + "'");
            e.args.push_back(Expr{});
        } else {
            e.args.push_back(readExpr(n[key]));
        }
    }
    return e;
}

Easing SceneReader::readEasing(const YAML::Node& n) {
    static const std::map<std::string, Easing> easings = {
        {"linear", Easing::Linear},    {"ease-in", Easing::EaseIn},
        {"ease-out", Easing::EaseOut}, {"ease-in-out", Easing::EaseInOut},
        {"smooth", Easing::EaseInOut}, {"cubic", Easing::Cubic},
        {"hold", Easing::Hold}};
    auto it = n.IsScalar() ? easings.find(n.Scalar()) : easings.end();
    if (it != easings.end()) return it->second;
    std::vector<std::string> names;
    names.reserve(easings.size());
    for (const auto& [k, v] : easings) names.push_back(k);
    error(n, "unknown easing '" + (n.IsScalar() ? n.Scalar() : std::string("?")) + "'" +
                 (n.IsScalar() ? didYouMean(n.Scalar(), names) : "") +
                 " (expected linear, ease-in, ease-out, ease-in-out, smooth, cubic or hold)");
    return Easing::EaseInOut;
}

Expr SceneReader::readTrack(const YAML::Node& n) {
    Expr e;
    e.kind = Expr::Kind::Track;
    e.loc = locOf(n);
    checkKeys(n, {"track"}, "track");
    const YAML::Node keys = n["track"];
    if (!keys.IsSequence() || keys.size() == 0) {
        error(keys, "track takes a list of keyframes [time, value] or [time, value, easing]");
        return e;
    }
    for (const auto& k : keys) {
        Keyframe key;
        key.loc = locOf(k);
        if (!k.IsSequence() || k.size() < 2 || k.size() > 3) {
            error(k, "a keyframe is [time, value] or [time, value, easing]");
            continue;
        }
        if (!readNumber(k[0], key.timeSec) || key.timeSec < 0)
            error(k[0], "keyframe time must be a number of seconds >= 0");
        else
            noteKeyTime(key.timeSec, key.loc, "keyframe");
        const bool isVector = k[1].IsSequence();
        if (e.keys.empty()) e.vectorTrack = isVector;
        if (isVector != e.vectorTrack) {
            error(k[1], std::string("every keyframe of a track holds the same kind of value; this track holds ") +
                            (e.vectorTrack ? "vectors" : "numbers"));
        } else if (isVector) {
            if (k[1].size() != 3)
                error(k[1], "a vector keyframe value is [x, y, z]");
            else
                for (int i = 0; i < 3; ++i)
                    if (!readNumber(k[1][i], key.vector[i])) error(k[1][i], "vector component must be a number");
        } else if (!readNumber(k[1], key.value)) {
            error(k[1], "keyframe value must be a number (e.g. 1.5, 90deg, 2pi/3) or a vector [x, y, z]");
        }
        if (k.size() == 3) key.easing = readEasing(k[2]);
        if (!e.keys.empty() && key.timeSec <= e.keys.back().timeSec)
            error(k, "keyframes must be in increasing time order (" + seconds(key.timeSec) + " comes after " +
                         seconds(e.keys.back().timeSec) + ")");
        e.keys.push_back(key);
    }
    return e;
}

namespace {

// Each ${name} of a text becomes a reference, so undefined names are caught
// like any other.
void addFieldRefs(const std::vector<TemplateField>& fields, TextDef& t) {
    for (const TemplateField& f : fields) {
        Expr ref;
        ref.kind = Expr::Kind::Ref;
        ref.ref = f.name;
        ref.loc = t.loc;
        t.fields.push_back(ref);
    }
}

}  // namespace

// Markup is checked at load, so a typo fails with its position.
TextDef SceneReader::readText(const YAML::Node& n) {
    TextDef t;
    t.loc = locOf(n);
    t.markup = n.Scalar();
    try {
        // The markup is checked with every field as a plain 0 (built in one pass:
        // linear however many fields there are).
        const auto fields = parseTemplate(t.markup);
        std::string sample;
        std::size_t copied = 0;
        for (const TemplateField& f : fields) {
            sample.append(t.markup, copied, f.begin - copied).append("0");
            copied = f.end;
        }
        sample.append(t.markup, copied, std::string::npos);
        text::parseMarkup(sample);
        addFieldRefs(fields, t);
    } catch (const InputError& e) {
        error(n, e.what());
        t.fields.clear();
        t.markup.clear();
    }
    return t;
}

// Captions: ${...} fields and nothing else, no markup.
TextDef SceneReader::readPlainText(const YAML::Node& n) {
    TextDef t;
    t.loc = locOf(n);
    t.markup = n.Scalar();
    try {
        addFieldRefs(parseTemplate(t.markup), t);
    } catch (const InputError& e) {
        error(n, e.what());
        t.fields.clear();
    }
    return t;
}

}  // namespace cgem::scene::yaml
