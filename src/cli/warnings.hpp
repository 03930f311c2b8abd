#pragma once
// How the CLI reports warnings: buffered, then printed grouped. Warnings with the
// same text (what follows "warning: ") are one line: the first position's, with
// "(and N more uses, at L:C, L:C, ...)" for the others, so a non-unit axis
// written at eight places is one line, not eight; a position already reported
// (every frame evaluates the same expressions) is never reported again. Known
// warnings get their fix appended (a non-unit axis: write {normalize: ...}).
#include "core/diagnostics.hpp"

#include <cstddef>
#include <iosfwd>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace cgem::cli {

// `text` safe to print on a terminal: control bytes (ESC, OSC, BEL, ... and the
// C1 controls), which a scene file could carry into a message, become \xNN;
// newlines and tabs stay.
std::string terminalSafe(const std::string& text);

class WarningPrinter {
public:
    // At most this many further positions are listed, then "...".
    static constexpr std::size_t kListedPositions = 4;

    explicit WarningPrinter(std::ostream& err) : err_(err) {}
    WarningPrinter(const WarningPrinter&) = delete;
    WarningPrinter& operator=(const WarningPrinter&) = delete;
    // Prints what is still buffered (e.g. when a command fails mid-way).
    ~WarningPrinter();

    // The sink to hand to the loader and evaluator; it only buffers.
    WarningSink sink();
    // Prints every group with positions not yet reported, in order of first
    // appearance. Call after loading a scene (also when loading throws, before
    // the error) and at the end of a command.
    void flush();

private:
    struct Group {
        std::string text;  // after "warning: "; the whole message when it has no position
        std::vector<std::string> positions;  // "file:line:column", not yet printed
    };
    void add(const std::string& message);

    std::ostream& err_;
    std::vector<Group> groups_;
    std::map<std::string, std::size_t> groupOf_;  // text -> index in groups_
    std::set<std::string> seen_;  // every message added so far
};

// The fix for a warning text, or "" when there is none to suggest; for a
// non-unit axis (math::nonUnitAxisWarning): "to normalize on purpose, write ...".
std::string fixFor(const std::string& warningText);

}  // namespace cgem::cli
