// One way to stop work in every layer: a token's question, and Cancelled
// saying which signal asked.
#include "core/cancel.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace cgem {
namespace {

TEST(Cancel, ADefaultTokenNeverAsks) {
    const StopToken never;
    EXPECT_FALSE(never.canAsk());
    EXPECT_EQ(never.asked(), 0);
    EXPECT_NO_THROW(never.throwIfAsked());
}

// A handler's flag: nothing until a signal is stored, then that signal,
// carried by the exception to whoever reports it.
TEST(Cancel, AFlagTokenStopsWithTheSignalStored) {
    std::atomic<int> flag{0};
    const StopToken token = StopToken::onFlag(flag);
    EXPECT_TRUE(token.canAsk());
    EXPECT_NO_THROW(token.throwIfAsked());
    flag = SIGTERM;
    EXPECT_EQ(token.asked(), SIGTERM);
    try {
        token.throwIfAsked();
        ADD_FAILURE() << "no Cancelled";
    } catch (const Cancelled& c) {
        EXPECT_EQ(c.signal, SIGTERM);
        EXPECT_EQ(std::string(c.what()), "stopped by signal " + std::to_string(SIGTERM));
    }
}

// A question that says only "stop" (true) is a request of no signal.
TEST(Cancel, AQuestionsOwnRequestCarriesNoSignal) {
    const StopToken token([] { return 1; });
    try {
        token.throwIfAsked();
        ADD_FAILURE() << "no Cancelled";
    } catch (const Cancelled& c) {
        EXPECT_EQ(c.signal, 0);
        EXPECT_STREQ(c.what(), "stopped on request");
    }
}

}  // namespace
}  // namespace cgem
