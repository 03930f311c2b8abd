// scenes/README.md is the teacher's reference for the scene language; these
// tests keep it honest. The objects table must list exactly the kinds of
// objectKinds() with exactly their properties (required ones bold, every
// default as PropSpec::defaultText writes it), the common-properties table
// exactly commonProps(), the operations table exactly operations() (each as its
// `syntax` writes it), the built-in values table exactly builtinValues(); and
// every complete example (a ```yaml block starting with `cgem: 1`) must load
// and evaluate without an error or a warning.
#include "core/diagnostics.hpp"
#include "core/error.hpp"
#include "scene/evaluate.hpp"
#include "scene/load_yaml.hpp"
#include "scene/objects/schema.hpp"
#include "scene/operations.hpp"
#include "scene/scene.hpp"
#include "support/files.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace cgem::scene {
namespace {

const std::string kReadme = std::string(CGEM_SOURCE_DIR) + "/scenes/README.md";

std::string readme() { return cgem::test::readText(kReadme); }

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

std::string trim(const std::string& s) {
    const size_t b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// The cells of a table row "| a | b \| c | d |": split at unescaped '|', with
// "\|" read as '|' (as GitHub renders it, also inside code spans).
std::vector<std::string> cells(const std::string& row) {
    std::vector<std::string> out;
    std::string cell;
    for (size_t i = 0; i < row.size(); ++i) {
        if (row[i] == '\\' && i + 1 < row.size() && row[i + 1] == '|') {
            cell += '|';
            ++i;
        } else if (row[i] == '|') {
            out.push_back(trim(cell));
            cell.clear();
        } else {
            cell += row[i];
        }
    }
    // "| a | b |" splits into "", "a", "b" and a trailing "": drop the ends.
    if (!out.empty()) out.erase(out.begin());
    return out;
}

struct Row {
    int line = 0;  // 1-based, for messages
    std::vector<std::string> cells;
};

// The rows of the one table whose header row is exactly `header`.
std::vector<Row> table(const std::string& text, const std::string& header) {
    const auto all = lines(text);
    std::vector<Row> rows;
    int found = 0;
    for (size_t i = 0; i < all.size(); ++i) {
        if (all[i] != header) continue;
        ++found;
        size_t j = i + 2;  // past the header and the |---| row
        for (; j < all.size() && !all[j].empty() && all[j][0] == '|'; ++j)
            rows.push_back(Row{static_cast<int>(j + 1), cells(all[j])});
    }
    EXPECT_EQ(found, 1) << "README.md should have exactly one table with the header\n" << header;
    return rows;
}

// "`name`" -> "name"; anything else -> "".
std::string codeName(const std::string& cell) {
    if (cell.size() < 3 || cell.front() != '`' || cell.back() != '`') return "";
    const std::string inner = cell.substr(1, cell.size() - 2);
    return inner.find('`') == std::string::npos ? inner : "";
}

struct ListedProp {
    std::string name;
    bool bold = false;
    bool hasDefault = false;
    std::string defaultText;
};

// A properties cell: items separated by ", ", each "**`name`**" (required),
// "`name`" (optional, no default) or "`name` (default)". The default may hold
// parentheses, brackets, commas and code spans. Anything else is an error.
std::vector<ListedProp> parseProperties(const std::string& cell, std::string& error) {
    std::vector<ListedProp> out;
    size_t i = 0;
    auto fail = [&](const std::string& what) {
        error = what + " at column " + std::to_string(i + 1) + " of \"" + cell + "\"";
        return out;
    };
    while (i < cell.size()) {
        ListedProp p;
        if (cell.compare(i, 3, "**`") == 0) {
            p.bold = true;
            i += 2;
        }
        if (cell[i] != '`') return fail("expected `name` or **`name`**");
        const size_t close = cell.find('`', i + 1);
        if (close == std::string::npos) return fail("unclosed `");
        p.name = cell.substr(i + 1, close - i - 1);
        i = close + 1;
        if (p.bold) {
            if (cell.compare(i, 2, "**") != 0) return fail("expected ** after a bold name");
            i += 2;
        }
        if (cell.compare(i, 2, " (") == 0) {
            i += 2;
            const size_t start = i;
            int depth = 1;
            bool inCode = false;
            for (; i < cell.size(); ++i) {
                if (cell[i] == '`')
                    inCode = !inCode;
                else if (!inCode && cell[i] == '(')
                    ++depth;
                else if (!inCode && cell[i] == ')' && --depth == 0)
                    break;
            }
            if (i == cell.size()) return fail("unclosed ( after `" + p.name + "`");
            p.hasDefault = true;
            p.defaultText = cell.substr(start, i - start);
            ++i;
        }
        out.push_back(p);
        if (i == cell.size()) break;
        if (cell.compare(i, 2, ", ") != 0) return fail("expected \", \" after `" + p.name + "`");
        i += 2;
    }
    return out;
}

std::string shortest(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

TEST(ReadmeTest, ObjectsTableMatchesTheSchemas) {
    const auto rows = table(readme(), "| kind | properties (required in bold) | draws |");
    std::map<std::string, const Row*> listed;
    for (const Row& r : rows) {
        ASSERT_EQ(r.cells.size(), 3u) << "README.md:" << r.line << ": a kind's row has three cells";
        const std::string name = codeName(r.cells[0]);
        EXPECT_FALSE(name.empty()) << "README.md:" << r.line << ": the first cell is `kind`, got " << r.cells[0];
        EXPECT_TRUE(listed.emplace(name, &r).second)
            << "README.md:" << r.line << ": kind '" << name << "' listed twice";
    }
    std::set<std::string> kinds;
    for (const KindSpec* k : objectKinds()) kinds.insert(k->name);
    for (const auto& [name, row] : listed)
        EXPECT_TRUE(kinds.count(name)) << "README.md:" << row->line << ": lists kind '" << name
                                       << "', which has no schema";

    for (const KindSpec* k : objectKinds()) {
        const auto it = listed.find(k->name);
        if (it == listed.end()) {
            ADD_FAILURE() << "README.md's objects table has no row for kind '" << k->name << "'";
            continue;
        }
        const Row& row = *it->second;
        const std::string where = "README.md:" + std::to_string(row.line) + ": " + k->name + ": ";
        std::string error;
        const auto props = parseProperties(row.cells[1], error);
        EXPECT_TRUE(error.empty()) << where << error;

        std::vector<std::string> listedNames, schemaNames;
        for (const ListedProp& p : props) listedNames.push_back(p.name);
        for (const PropSpec& p : k->props) schemaNames.push_back(p.name);
        EXPECT_EQ(std::set<std::string>(listedNames.begin(), listedNames.end()),
                  std::set<std::string>(schemaNames.begin(), schemaNames.end()))
            << where << "the properties differ from the schema's";
        EXPECT_EQ(listedNames.size(), std::set<std::string>(listedNames.begin(), listedNames.end()).size())
            << where << "a property is listed twice";

        for (const ListedProp& p : props) {
            const PropSpec* spec = k->find(p.name);
            if (!spec) continue;  // reported above
            EXPECT_EQ(p.bold, spec->required) << where << "`" << p.name << "` is "
                                              << (spec->required ? "required: write it bold" : "optional: not bold");
            if (spec->defaultText.empty()) {
                EXPECT_FALSE(p.hasDefault)
                    << where << "`" << p.name << "` has no default, the README shows (" << p.defaultText << ")";
            } else {
                EXPECT_EQ(p.hasDefault ? p.defaultText : std::string("(none)"), spec->defaultText)
                    << where << "the default of `" << p.name << "`";
            }
        }

        // What the schema says besides the properties: a default opacity and colour.
        const std::string& draws = row.cells[2];
        if (k->defaultOpacity != 1.0) {
            EXPECT_NE(draws.find("default opacity " + shortest(k->defaultOpacity)), std::string::npos)
                << where << "the draws cell should say \"default opacity " << shortest(k->defaultOpacity) << "\"";
        } else {
            EXPECT_EQ(draws.find("default opacity"), std::string::npos) << where << "is opaque by default";
        }
        if (!k->defaultColor.empty()) {
            EXPECT_NE(draws.find(k->defaultColor), std::string::npos)
                << where << "the draws cell should say it is " << k->defaultColor;
        }
    }
}

TEST(ReadmeTest, CommonPropertiesMatchCommonProps) {
    const auto rows = table(readme(), "| property | meaning |");
    std::vector<std::string> listed, common;
    for (const Row& r : rows) {
        ASSERT_EQ(r.cells.size(), 2u) << "README.md:" << r.line;
        listed.push_back(codeName(r.cells[0]));
        EXPECT_FALSE(listed.back().empty()) << "README.md:" << r.line << ": the first cell is `name`";
    }
    for (const CommonProp& c : commonProps()) common.push_back(c.name);
    EXPECT_EQ(listed, common) << "the common properties, in commonProps()'s order";
}

TEST(ReadmeTest, OperationsTableListsEveryOperation) {
    const auto rows = table(readme(), "| operation | written | result |");
    std::vector<std::string> listed, keys;
    for (const Row& r : rows) {
        ASSERT_EQ(r.cells.size(), 3u) << "README.md:" << r.line;
        const std::string key = codeName(r.cells[0]);
        EXPECT_FALSE(key.empty()) << "README.md:" << r.line << ": the first cell is `key`, got " << r.cells[0];
        listed.push_back(key);
        // The written form is the operation's own syntax (code spans around it).
        if (const Operation* op = findOperation(key)) {
            std::string written;
            for (char c : r.cells[1])
                if (c != '`') written += c;
            EXPECT_EQ(written, op->syntax) << "README.md:" << r.line << ": how `" << key << "` is written";
        }
    }
    for (const Operation& op : operations()) keys.push_back(op.key);
    EXPECT_EQ(std::set<std::string>(listed.begin(), listed.end()), std::set<std::string>(keys.begin(), keys.end()));
    EXPECT_EQ(listed.size(), keys.size()) << "every operation once";
}

TEST(ReadmeTest, BuiltinValuesTableListsEveryBuiltin) {
    const auto rows = table(readme(), "| name | value |");
    std::set<std::string> listed, builtins;
    for (const Row& r : rows) {
        ASSERT_EQ(r.cells.size(), 2u) << "README.md:" << r.line;
        std::istringstream names(r.cells[0]);
        for (std::string n; std::getline(names, n, ',');) {
            const std::string name = codeName(trim(n));
            EXPECT_FALSE(name.empty()) << "README.md:" << r.line << ": names are `x`, `y`, ...";
            listed.insert(name);
        }
    }
    for (const auto& [name, value] : builtinValues()) builtins.insert(name);
    EXPECT_EQ(listed, builtins);
}

struct Example {
    int line = 0;  // of the block's first line
    std::string text;
};

std::vector<Example> completeExamples(const std::string& text) {
    std::vector<Example> out;
    const auto all = lines(text);
    for (size_t i = 0; i < all.size(); ++i) {
        if (all[i] != "```yaml") continue;
        Example e;
        e.line = static_cast<int>(i + 2);
        size_t j = i + 1;
        for (; j < all.size() && all[j] != "```"; ++j) e.text += all[j] + "\n";
        EXPECT_LT(j, all.size()) << "README.md:" << i + 1 << ": unclosed ```yaml block";
        if (e.text.rfind("cgem: 1", 0) == 0) out.push_back(e);
        i = j;
    }
    return out;
}

TEST(ReadmeTest, EveryCompleteExampleLoadsAndEvaluates) {
    const auto examples = completeExamples(readme());
    EXPECT_GE(examples.size(), 4u) << "a first scene and the three complete examples";
    for (const Example& e : examples) {
        SCOPED_TRACE("the example at README.md:" + std::to_string(e.line));
        WarningLog log;
        try {
            // Blank lines first, so that messages give the README's own line numbers.
            const std::string text = std::string(static_cast<size_t>(e.line - 1), '\n') + e.text;
            const Scene s = loadSceneString(text, "scenes/README.md", log.sink());
            const long long n = frameCount(s.settings);
            for (long long frame : {0LL, n / 2, n - 1}) {
                const double t = static_cast<double>(frame) / s.settings.fps;
                const DrawList d = evaluate(s, t, log.sink());
                EXPECT_FALSE(d.primitives.empty() && d.texts.empty() && d.labels.empty())
                    << "frame " << frame << " draws nothing";
            }
        } catch (const InputError& err) {
            ADD_FAILURE() << err.what();
        }
        for (const std::string& w : log.messages) ADD_FAILURE() << "unexpected warning: " << w;
    }
}

}  // namespace
}  // namespace cgem::scene
