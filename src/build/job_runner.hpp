#pragma once
// Runs commands as child processes, a few at a time: cgem build's renders,
// each in its own process (its own GL context and encoders), so -j N renders
// N scenes side by side.
#include <functional>
#include <string>
#include <vector>

namespace cgem::build {

struct Job {
    std::vector<std::string> argv;  // argv[0] is the program's path
};

struct JobResult {
    bool started = false;
    int exitCode = -1;  // when it exited
    int signal = 0;  // when a signal ended it
    bool ok() const { return started && signal == 0 && exitCode == 0; }
};

// What a failed job does to those not yet started.
enum class AfterFailure {
    Stop,  // start no more (jobs that depend on each other)
    KeepGoing,  // start the rest (independent jobs: one scene's failure is no reason to skip another's)
};

// Runs the jobs in order, at most `parallel` at once. After a SIGINT/SIGTERM
// to this process (passed on to the running children), and after a failure
// when `afterFailure` says Stop, no more are started; the running ones are
// waited for. onDone is called (on this thread) as each ends. `stopSignal`
// is set to the signal that stopped the run, 0 if none.
std::vector<JobResult> runJobs(const std::vector<Job>& jobs, int parallel, AfterFailure afterFailure,
                               const std::function<void(std::size_t, const JobResult&)>& onDone, int& stopSignal);

}  // namespace cgem::build
