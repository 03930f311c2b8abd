#pragma once
// Warnings are never silent: library code reports them to a sink the caller
// chooses (the CLI prints them to stderr; tests collect them).
#include <functional>
#include <string>
#include <vector>

namespace cgem {

using WarningSink = std::function<void(const std::string& message)>;

// A sink that keeps every warning, for tests and for callers that print later.
struct WarningLog {
    std::vector<std::string> messages;
    WarningSink sink() {
        return [this](const std::string& m) { messages.push_back(m); };
    }
};

}  // namespace cgem
