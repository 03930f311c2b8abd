// cgem eval: every named value at a time, as text and as JSON. The numbers are
// checked against an independent computation (GLM's own rotation) and against
// the evaluator's doubles exactly (what is printed reads back as the same double).
#include "app/value_text.hpp"
#include "scene/evaluate.hpp"
#include "scene/load_yaml.hpp"
#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace {

using Result = cgem::test::CliResult;
constexpr auto& run = cgem::test::runCli;

// Values deliberately out of dependency order: eval prints them as written.
const char* kScene = R"(cgem: 1
settings: {duration: 2}
values:
  Rv: {rotate: v, axis: a, angle: theta}
  theta: {track: [[0, 0], [2, 90deg, linear]]}
  a: {normalize: [1, 2, 2]}
  v: [0.3, -1.2, 2.5]
  d: {dot: [a, v]}
)";
const std::vector<std::string> kNames = {"Rv", "theta", "a", "v", "d"};

class EvalTest : public cgem::test::TempDirTest {
protected:
    void SetUp() override { scene_ = write("s.yaml", kScene); }
    // The evaluator's own doubles, for the exact comparisons.
    cgem::scene::Environment evaluated(const std::string& path, double t) {
        cgem::WarningLog log;
        return cgem::scene::evaluateValues(cgem::scene::loadSceneFile(path, log.sink()), t, log.sink());
    }
    std::string scene_;
};

// Every number in a text, read with strtod (so "1e-05", "-0" and "inf" too).
std::vector<double> doublesIn(const std::string& s) {
    std::vector<double> out;
    const char* p = s.c_str();
    while (*p) {
        const bool starts = std::isdigit(static_cast<unsigned char>(*p)) ||
                            (*p == '-' && (std::isdigit(static_cast<unsigned char>(p[1])) || p[1] == 'i'));
        if (!starts) {
            ++p;
            continue;
        }
        char* end = nullptr;
        out.push_back(std::strtod(p, &end));
        p = end;
    }
    return out;
}

// "name = value" lines.
std::vector<std::pair<std::string, std::string>> assignments(const std::string& out) {
    std::vector<std::pair<std::string, std::string>> rows;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);) {
        const auto eq = line.find(" = ");
        if (eq == std::string::npos) throw std::runtime_error("not 'name = value': " + line);
        rows.emplace_back(line.substr(0, eq), line.substr(eq + 3));
    }
    return rows;
}

// ---- a small strict JSON reader (RFC 8259 grammar; no extensions) ----------

struct Json {
    enum Kind { Null, Bool, Number, String, Array, Object } kind = Null;
    double number = 0;
    std::string text;
    std::vector<Json> items;  // Array
    std::vector<std::pair<std::string, Json>> members;  // Object, in order
    const Json& at(const std::string& key) const {
        for (const auto& [k, v] : members)
            if (k == key) return v;
        throw std::runtime_error("no key " + key);
    }
};

class JsonReader {
public:
    explicit JsonReader(std::string s) : s_(std::move(s)) {}
    Json document() {
        Json v = value();
        space();
        if (i_ != s_.size()) fail("trailing text");
        return v;
    }

private:
    [[noreturn]] void fail(const std::string& why) const {
        throw std::runtime_error("invalid JSON at offset " + std::to_string(i_) + ": " + why);
    }
    void space() {
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t' || s_[i_] == '\r')) ++i_;
    }
    bool eat(char c) {
        space();
        if (i_ < s_.size() && s_[i_] == c) return ++i_, true;
        return false;
    }
    void expect(char c) {
        if (!eat(c)) fail(std::string("expected '") + c + "'");
    }
    bool digit() const { return i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_])); }
    std::string string() {
        expect('"');
        std::string out;
        while (i_ < s_.size() && s_[i_] != '"') {
            if (static_cast<unsigned char>(s_[i_]) < 0x20) fail("control character in a string");
            if (s_[i_] == '\\') {
                ++i_;
                if (i_ >= s_.size() || std::string("\"\\/bfnrtu").find(s_[i_]) == std::string::npos) fail("bad escape");
                if (s_[i_] == 'u') i_ += 4;  // not needed here beyond being well-formed
            }
            out += s_[i_++];
        }
        if (i_ >= s_.size()) fail("unterminated string");
        ++i_;
        return out;
    }
    Json value() {
        space();
        if (i_ >= s_.size()) fail("unexpected end");
        Json v;
        const char c = s_[i_];
        if (c == '{') {
            v.kind = Json::Object;
            ++i_;
            if (eat('}')) return v;
            do {
                space();
                std::string key = string();
                expect(':');
                v.members.emplace_back(std::move(key), value());
            } while (eat(','));
            expect('}');
        } else if (c == '[') {
            v.kind = Json::Array;
            ++i_;
            if (eat(']')) return v;
            do v.items.push_back(value());
            while (eat(','));
            expect(']');
        } else if (c == '"') {
            v.kind = Json::String;
            v.text = string();
        } else if (s_.compare(i_, 4, "null") == 0) {
            i_ += 4;
        } else if (s_.compare(i_, 4, "true") == 0 || s_.compare(i_, 5, "false") == 0) {
            v.kind = Json::Bool;
            i_ += s_[i_] == 't' ? 4u : 5u;
        } else {
            // -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
            const std::size_t start = i_;
            if (s_[i_] == '-') ++i_;
            if (!digit()) fail("not a value");
            if (s_[i_] == '0')
                ++i_;
            else
                while (digit()) ++i_;
            if (i_ < s_.size() && s_[i_] == '.') {
                ++i_;
                if (!digit()) fail("digits after '.'");
                while (digit()) ++i_;
            }
            if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
                ++i_;
                if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
                if (!digit()) fail("digits in the exponent");
                while (digit()) ++i_;
            }
            v.kind = Json::Number;
            v.number = std::strtod(s_.substr(start, i_ - start).c_str(), nullptr);
        }
        return v;
    }
    std::string s_;
    std::size_t i_ = 0;
};

Json parseJson(const std::string& s) { return JsonReader(s).document(); }

TEST(JsonReader, RejectsWhatJsonCannotSay) {
    EXPECT_NO_THROW(parseJson(R"({"a": [1, -0.5, 1e+20, null], "b": "x"})"));
    for (const char* bad : {"[inf]", "[nan]", "[-inf]", "[1,]", "{\"a\" 1}", "[01]", "[1.]", "{\"a\": 1} x", "[.5]"})
        EXPECT_THROW(parseJson(bad), std::runtime_error) << bad;
}

// R(v) by GLM's own construction (glm::rotate normalizes the axis itself).
glm::dvec3 glmRotate(const glm::dvec3& v, const glm::dvec3& axis, double angle) {
    return glm::dvec3(glm::rotate(glm::dmat4(1.0), angle, axis) * glm::dvec4(v, 0.0));
}

// GLM indexes by int (glm::length_t), the printed numbers by size_t: these
// take the latter. entry() is by row and column (GLM's m[column][row]).
double component(const glm::dvec3& v, std::size_t k) { return v[static_cast<glm::length_t>(k)]; }
double entry(const glm::dmat3& m, std::size_t row, std::size_t column) {
    return m[static_cast<glm::length_t>(column)][static_cast<glm::length_t>(row)];
}

}  // namespace

TEST_F(EvalTest, PrintsEveryValueInFileOrderMatchingAnIndependentComputation) {
    const double t = 0.5;
    Result r = run({"eval", scene_, "--time", "0.5"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "") << "a unit axis, so no warnings";
    const auto rows = assignments(r.out);
    ASSERT_EQ(rows.size(), kNames.size()) << r.out;
    for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].first, kNames[i]) << r.out;

    // Independently: theta is linear from 0 to pi/2 over 2 s; a = (1, 2, 2) / 3.
    const double theta = std::numbers::pi / 2 * (t / 2);
    const glm::dvec3 axis(1, 2, 2), v(0.3, -1.2, 2.5), a = axis / 3.0;
    const glm::dvec3 rv = glmRotate(v, axis, theta);
    const std::vector<double> printedRv = doublesIn(rows[0].second);
    ASSERT_EQ(printedRv.size(), 3u) << rows[0].second;
    EXPECT_EQ(rows[0].second.front(), '(');
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(printedRv[k], component(rv, k), 1e-14) << "Rv[" << k << "]";
    EXPECT_NEAR(std::strtod(rows[1].second.c_str(), nullptr), theta, 1e-16);
    const std::vector<double> printedA = doublesIn(rows[2].second);
    ASSERT_EQ(printedA.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(printedA[k], component(a, k), 1e-16);
    EXPECT_EQ(rows[3].second, "(0.3, -1.2, 2.5)");
    EXPECT_NEAR(std::strtod(rows[4].second.c_str(), nullptr), glm::dot(a, v), 1e-15);
    // A rotation keeps lengths: |R(v)| = |v|.
    EXPECT_NEAR(glm::length(glm::dvec3(printedRv[0], printedRv[1], printedRv[2])), glm::length(v), 1e-14);
}

TEST_F(EvalTest, EveryPrintedNumberReadsBackAsTheEvaluatorsDouble) {
    for (const char* t : {"0", "0.5", "1.3", "2"}) {
        Result r = run({"eval", scene_, "--time", t});
        ASSERT_EQ(r.code, 0) << r.err;
        const cgem::scene::Environment env = evaluated(scene_, std::strtod(t, nullptr));
        for (const auto& [name, text] : assignments(r.out)) {
            const cgem::scene::Value& v = env.at(name);
            const std::vector<double> n = doublesIn(text);
            if (v.type == cgem::scene::ValueType::Scalar) {
                ASSERT_EQ(n.size(), 1u) << text;
                EXPECT_EQ(n[0], v.scalar) << name << " = " << text << " at t = " << t;
                EXPECT_EQ(text, cgem::app::exact(v.scalar));
            } else {
                ASSERT_EQ(n.size(), 3u) << text;
                for (std::size_t k = 0; k < 3; ++k)
                    EXPECT_EQ(n[k], component(v.vector, k)) << name << " = " << text << " at t = " << t;
            }
        }
    }
}

TEST_F(EvalTest, DefaultTimeIsZero) {
    Result r = run({"eval", scene_});
    ASSERT_EQ(r.code, 0) << r.err;
    Result zero = run({"eval", scene_, "--time", "0"});
    EXPECT_EQ(r.out, zero.out);
    const auto rows = assignments(r.out);
    EXPECT_EQ(rows[1].second, "0");  // theta at t = 0
    EXPECT_EQ(rows[0].second, "(0.3, -1.2, 2.5)");  // R(v) by 0 is v exactly
}

TEST_F(EvalTest, JsonParsesAndHoldsTheSameNumbersInFileOrder) {
    Result r = run({"eval", scene_, "--time", "1.3", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const Json doc = parseJson(r.out);
    ASSERT_EQ(doc.kind, Json::Object);
    ASSERT_EQ(doc.members.size(), 2u);
    EXPECT_EQ(doc.members[0].first, "time");
    EXPECT_EQ(doc.members[0].second.number, 1.3);
    const Json& values = doc.at("values");
    ASSERT_EQ(values.members.size(), kNames.size());
    const cgem::scene::Environment env = evaluated(scene_, 1.3);
    for (std::size_t i = 0; i < kNames.size(); ++i) {
        const auto& [name, entry] = values.members[i];
        EXPECT_EQ(name, kNames[i]);
        const cgem::scene::Value& v = env.at(name);
        ASSERT_EQ(entry.members.size(), 2u) << name;
        EXPECT_EQ(entry.members[0].first, "type");
        if (v.type == cgem::scene::ValueType::Scalar) {
            EXPECT_EQ(entry.at("type").text, "number");
            EXPECT_EQ(entry.at("value").number, v.scalar) << name;
        } else {
            EXPECT_EQ(entry.at("type").text, "vector");
            const Json& arr = entry.at("value");
            ASSERT_EQ(arr.items.size(), 3u);
            for (std::size_t k = 0; k < 3; ++k)
                EXPECT_EQ(arr.items[k].number, component(v.vector, k)) << name << "[" << k << "]";
        }
    }
}

// inf cannot be written in JSON: null, a warning naming the value, exit 0.
// A value that overflows is an error where it is computed (the evaluator checks
// every operation's result), so eval never has to print inf or invalid JSON.
TEST_F(EvalTest, NonFiniteValuesAreAnErrorAtTheOperation) {
    const std::string scene = write("big.yaml", "values:\n  ok: 2\n  big: {dot: [[1e200, 0, 0], [1e200, 0, 0]]}\n");
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"eval", scene, "--json"}, std::vector<std::string>{"eval", scene}}) {
        Result r = run(args);
        EXPECT_EQ(r.code, 2) << r.err;
        EXPECT_NE(r.err.find(scene + ":3:8: error: 'dot' gives a value that is not finite: inf"), std::string::npos)
            << r.err;
        EXPECT_EQ(r.out, "");
    }
}

TEST_F(EvalTest, TimeOutsideTheSceneIsAnError) {
    for (const char* t : {"-1", "2.0001", "-0.5", "nan"}) {
        Result r = run({"eval", scene_, "--time", t});
        EXPECT_EQ(r.code, 2) << t;
        EXPECT_NE(r.err.find(": must be within the scene's duration, 0..2 s"), std::string::npos) << r.err;
        EXPECT_EQ(r.out, "") << t;
    }
    EXPECT_NE(run({"eval", scene_, "--time", "-1"}).err.find("--time -1: must be within"), std::string::npos);
    EXPECT_EQ(run({"eval", scene_, "--time", "2"}).code, 0);
    EXPECT_EQ(run({"eval", (dir_ / "missing.yaml").string()}).code, 2);
}

TEST_F(EvalTest, NonUnitAxisWarnsOnceAtEvalToo) {
    std::string text = kScene;
    text.replace(text.find("{normalize: [1, 2, 2]}"), std::string("{normalize: [1, 2, 2]}").size(), "[1, 2, 2]");
    Result r = run({"eval", write("n.yaml", text), "--time", "1"});
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream in(r.err);
    int lines = 0;
    for (std::string line; std::getline(in, line);)
        lines += line.find("warning: axis has length 3") != std::string::npos;
    EXPECT_EQ(lines, 1) << r.err;
}

TEST(EvalHelp, ListsEval) {
    Result top = run({"--help"});
    EXPECT_NE(top.out.find("eval"), std::string::npos) << top.out;
    Result sub = run({"eval", "--help"});
    EXPECT_EQ(sub.code, 0);
    for (const char* flag : {"--time", "--json"}) EXPECT_NE(sub.out.find(flag), std::string::npos) << flag;
}

// The scene language has no matrix values yet, so matrices are checked through
// the formatter: rows of M (GLM stores columns), exact numbers, valid JSON.
TEST(ValueText, MatrixPrintsRowsExactly) {
    cgem::scene::Value m;
    m.type = cgem::scene::ValueType::Matrix;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) m.matrix[c][r] = 10 * r + c + 0.5;  // row r, column c
    EXPECT_EQ(cgem::app::valueText(m), "[[0.5, 1.5, 2.5], [10.5, 11.5, 12.5], [20.5, 21.5, 22.5]]");
    EXPECT_EQ(cgem::app::valueJson(m),
              R"({"type": "matrix", "value": [[0.5, 1.5, 2.5], [10.5, 11.5, 12.5], [20.5, 21.5, 22.5]]})");

    // A rotation's entries are full doubles: each must read back exactly, row by row.
    const glm::dmat3 rot(glm::rotate(glm::dmat4(1.0), 0.7, glm::dvec3(1, 2, 2)));
    m.matrix = rot;
    const std::vector<double> text = doublesIn(cgem::app::valueText(m));
    ASSERT_EQ(text.size(), 9u);
    const Json json = parseJson(cgem::app::valueJson(m));
    ASSERT_EQ(json.at("value").items.size(), 3u);
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) {
            EXPECT_EQ(text[3 * r + c], entry(rot, r, c)) << r << "," << c;
            EXPECT_EQ(json.at("value").items[r].items[c].number, entry(rot, r, c)) << r << "," << c;
        }
    // Rows, not columns: R(e_x) is the first column, so row 0 starts with R(e_x).x
    // and row 1 with R(e_x).y.
    const glm::dvec3 rx = glmRotate({1, 0, 0}, {1, 2, 2}, 0.7);
    EXPECT_NEAR(text[0], rx.x, 1e-15);
    EXPECT_NEAR(text[3], rx.y, 1e-15);
    EXPECT_NEAR(text[6], rx.z, 1e-15);
}

TEST(ValueText, NonFiniteAndScalarsAndVectors) {
    cgem::scene::Value v;
    v.type = cgem::scene::ValueType::Vector;
    v.vector = {0.1, -0.0, 1e-300};
    EXPECT_EQ(cgem::app::valueText(v), "(0.1, -0, 1e-300)");
    EXPECT_TRUE(cgem::scene::isFinite(v));
    v.vector.y = -INFINITY;
    EXPECT_FALSE(cgem::scene::isFinite(v));
    EXPECT_EQ(cgem::app::valueJson(v), R"({"type": "vector", "value": [0.1, null, 1e-300]})");
    cgem::scene::Value m;
    m.type = cgem::scene::ValueType::Matrix;
    m.matrix[2][1] = NAN;
    EXPECT_FALSE(cgem::scene::isFinite(m));
    EXPECT_NO_THROW(parseJson(cgem::app::valueJson(m)));
    cgem::scene::Value s;
    s.scalar = std::numbers::pi / 2;
    EXPECT_EQ(cgem::app::valueText(s), "1.5707963267948966");
    EXPECT_EQ(cgem::app::valueJson(s), R"({"type": "number", "value": 1.5707963267948966})");
    EXPECT_EQ(cgem::app::jsonString("a\"b\\c\n"), R"("a\"b\\c\u000a")");
    // Valid UTF-8 passes as it is; each byte of anything else becomes U+FFFD.
    EXPECT_EQ(cgem::app::jsonString("θ → ∥ 𝐯"), "\"θ → ∥ 𝐯\"");
    EXPECT_EQ(cgem::app::jsonString("out/\xff\xfe.mp4"), R"("out/\ufffd\ufffd.mp4")");
    EXPECT_EQ(cgem::app::jsonString("\xc0\xaf"), R"("\ufffd\ufffd")");  // overlong '/'
    EXPECT_EQ(cgem::app::jsonString("\xed\xa0\x80"), R"("\ufffd\ufffd\ufffd")");  // a surrogate
    EXPECT_EQ(cgem::app::jsonString("\xf4\x90\x80\x80"), R"("\ufffd\ufffd\ufffd\ufffd")");  // past U+10FFFF
    EXPECT_EQ(cgem::app::jsonString("a\xe2\x82"), R"("a\ufffd\ufffd")");  // cut short
    EXPECT_EQ(cgem::app::jsonString("\xf0\x9d\x90\xaf"), "\"\xf0\x9d\x90\xaf\"");  // U+1D42F, 4 bytes
}
