#include "cli/command_table.hpp"

#include <stdexcept>
#include <string>

namespace cgem::cli {

const std::vector<CommandInfo>& commandTable() {
    using W = CommandWeight;
    static const std::vector<CommandInfo> table = {
        {"render", W::Media,
         "Render a scene to video (.mp4, .webm, .avi, .gif, DIR/ for PNGs, .y4m, or - for y4m on stdout)"},
        {"still", W::Media,
         "Render one frame of a scene to an image (.png; .tif, .jpg and .exr work too), or of several scenes into a "
         "directory"},
        {"check", W::Light, "Validate a scene without rendering (no GL needed)"},
        {"eval", W::Light, "Print every named value of a scene at a time, as the file lists them (no GL needed)"},
        {"lint", W::Light,
         "Find what a paused frame would show wrong: text over text or shapes, text or shapes cut off, text too "
         "small, arrows end-on, shapes on top of each other (no GL needed); exit 1 when it finds any"},
        {"sheet", W::Media,
         "Put pictures in one grid, each captioned: image files, or scenes (SCENE.yaml: its middle frame; "
         "SCENE.yaml@T or @end)"},
        {"build", W::Media,
         "Render every scene's outputs that changed (content keys, no mtimes) and record them in OUT/manifest.json"},
        {"plan", W::Light,
         "Cut a scene's frames into parts on the 2 s keyframe grid, for render --frames on several machines and "
         "concat: one A-B a line"},
        {"concat", W::Media,
         "Join parts made with render --frames (in order) into one file by stream copy: .mp4, .webm or .avi"},
        {"matrix", W::Light, "Print M_R, the matrix of the rotation about an axis"},
    };
    return table;
}

std::string mediaCommandsText() {
    std::vector<std::string_view> names;
    for (const CommandInfo& c : commandTable())
        if (c.weight == CommandWeight::Media) names.push_back(c.name);
    std::string text;
    for (std::size_t i = 0; i < names.size(); ++i)
        text += std::string(i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + std::string(names[i]);
    return text;
}

void addCommands(CLI::App& app, bool withMedia) {
    for (const CommandInfo& c : commandTable())
        if (withMedia || c.weight == CommandWeight::Light)
            app.add_subcommand(std::string(c.name), std::string(c.summary));
}

CLI::App* commandIn(CLI::App& app, std::string_view name) {
    for (CLI::App* sub : app.get_subcommands({}))
        if (sub->get_name() == name) return sub;
    throw std::logic_error("cgem: no command \"" + std::string(name) + "\" (see cli/command_table.cpp)");
}

}  // namespace cgem::cli
