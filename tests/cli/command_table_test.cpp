// The command table is the one list of cgem's commands: both binaries'
// help follows it, the light binary hands over exactly its media commands,
// and the README lists exactly its commands, in its order.
#include "cli/command_table.hpp"
#include "cli/cli.hpp"
#include "cli_media/media_commands.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

using namespace cgem;

namespace {

std::vector<std::string> tableNames(bool withMedia) {
    std::vector<std::string> names;
    for (const cli::CommandInfo& c : cli::commandTable())
        if (withMedia || c.weight == cli::CommandWeight::Light) names.emplace_back(c.name);
    return names;
}

// The names under "Subcommands:" in --help, in order.
std::vector<std::string> helpCommands(cli::MediaCommands* media) {
    std::ostringstream out, err;
    EXPECT_EQ(cli::run({"--help"}, out, err, media), 0) << err.str();
    std::istringstream lines(out.str());
    std::vector<std::string> names;
    bool in = false;
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("Subcommands:", 0) == 0)
            in = true;
        else if (in && line.size() > 2 && line[0] == ' ' && line[2] != ' ')
            names.push_back(line.substr(2, line.find(' ', 2) - 2));
    }
    return names;
}

TEST(CommandTable, EachBinarysHelpListsItsCommandsInTheTablesOrder) {
    const auto media = cli::makeMediaCommands();
    EXPECT_EQ(helpCommands(media.get()), tableNames(true));
    EXPECT_EQ(helpCommands(nullptr), tableNames(false));
}

// A command's options are bound by the binary its weight says runs it: the
// light commands' by the light binary itself (a media command marked light
// would be listed there with nothing but --help).
TEST(CommandTable, EachCommandHasItsOptionsInTheBinaryThatRunsIt) {
    const auto media = cli::makeMediaCommands();
    for (const cli::CommandInfo& c : cli::commandTable()) {
        std::ostringstream out, err;
        const bool light = c.weight == cli::CommandWeight::Light;
        ASSERT_EQ(cli::run({std::string(c.name), "--help"}, out, err, light ? nullptr : media.get()), 0) << c.name;
        std::istringstream lines(out.str());
        int options = 0;
        for (std::string line; std::getline(lines, line);)
            if (line.size() > 2 && line.rfind("  ", 0) == 0 && line[2] != ' ' && line.rfind("  -h,--help", 0) != 0)
                ++options;
        EXPECT_GT(options, 0) << c.name << " has no options where it runs:\n" << out.str();
    }
}

TEST(CommandTable, TheLightBinaryHandsOverExactlyTheMediaCommandsAndTheHelp) {
    for (const cli::CommandInfo& c : cli::commandTable())
        EXPECT_EQ(cli::needsMediaCommands({std::string(c.name), "x.yaml"}), c.weight == cli::CommandWeight::Media)
            << c.name;
    EXPECT_TRUE(cli::needsMediaCommands({"--help"}));
    EXPECT_TRUE(cli::needsMediaCommands({"-h"}));
    EXPECT_FALSE(cli::needsMediaCommands({"--version"}));
    EXPECT_FALSE(cli::needsMediaCommands({}));
}

// What the light binary says when cgem-media is missing names the media
// commands, and no other, as a sentence.
TEST(CommandTable, TheMediaCommandsAsASentence) {
    const std::string text = cli::mediaCommandsText();
    for (const cli::CommandInfo& c : cli::commandTable())
        EXPECT_EQ(std::regex_search(text, std::regex("\\b" + std::string(c.name) + "\\b")),
                  c.weight == cli::CommandWeight::Media)
            << c.name << " in \"" << text << "\"";
    EXPECT_NE(text.find(" and "), std::string::npos) << text;
    EXPECT_EQ(text.find(", and"), std::string::npos) << text;
}

// README.md's "## Commands" block: a line "cgem NAME ..." per command.
TEST(CommandTable, TheReadmeListsEveryCommandInTheTablesOrder) {
    std::ifstream in(std::string(CGEM_SOURCE_DIR) + "/README.md");
    ASSERT_TRUE(in) << "README.md";
    std::vector<std::string> listed;
    bool section = false, block = false;
    const std::regex command(R"(^cgem ([a-z]+)\b)");
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("## ", 0) == 0) section = line == "## Commands";
        if (!section) continue;
        if (line.rfind("```", 0) == 0) {
            if (block) break;
            block = true;
            continue;
        }
        std::smatch m;
        if (block && std::regex_search(line, m, command)) listed.push_back(m[1]);
    }
    EXPECT_EQ(listed, tableNames(true));
}

}  // namespace
