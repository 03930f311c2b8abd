#include "build/job_runner.hpp"

#include "core/error.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <map>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace cgem::build {

namespace {

std::atomic<int> gSignal{0};
extern "C" void onSignal(int sig) { gSignal = sig; }

// SIGINT/SIGTERM set gSignal instead of ending the build, so it can stop the
// children and still record what finished; restored on the way out.
struct SignalScope {
    struct sigaction oldInt {
    }, oldTerm{};
    SignalScope() {
        gSignal = 0;
        struct sigaction sa {};
        sa.sa_handler = onSignal;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, &oldInt);
        sigaction(SIGTERM, &sa, &oldTerm);
    }
    ~SignalScope() {
        sigaction(SIGINT, &oldInt, nullptr);
        sigaction(SIGTERM, &oldTerm, nullptr);
    }
};

// fork and exec rather than posix_spawn, for one call between the two:
// PR_SET_PDEATHSIG, so a build that is killed (SIGKILL: no handler runs)
// takes its renders with it instead of leaving them running as orphans.
// They get SIGTERM, which a render takes as a stop: it removes its
// temporaries. exec's failure comes back through a close-on-exec pipe.
pid_t spawn(const Job& job) {
    std::vector<char*> argv;
    for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    int report[2];
    if (::pipe2(report, O_CLOEXEC) != 0)
        throw RuntimeError("cannot start " + job.argv[0] + ": pipe: " + std::strerror(errno));
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) {
        const int err = errno;
        ::close(report[0]);
        ::close(report[1]);
        throw RuntimeError("cannot start " + job.argv[0] + ": fork: " + std::strerror(err));
    }
    if (pid == 0) {  // the child: async-signal-safe calls only
        ::close(report[0]);
        int err = 0;
        if (::prctl(PR_SET_PDEATHSIG, SIGTERM) != 0)
            err = errno;
        else if (::getppid() != parent)
            ::_exit(128 + SIGTERM);  // the build died before the line above
        else {
            ::execve(argv[0], argv.data(), environ);
            err = errno;
        }
        [[maybe_unused]] const ssize_t n = ::write(report[1], &err, sizeof err);
        ::_exit(127);
    }
    ::close(report[1]);
    int err = 0;
    ssize_t n = 0;
    do n = ::read(report[0], &err, sizeof err);
    while (n < 0 && errno == EINTR);
    ::close(report[0]);
    if (n == static_cast<ssize_t>(sizeof err)) {
        ::waitpid(pid, nullptr, 0);
        throw RuntimeError("cannot start " + job.argv[0] + ": " + std::strerror(err));
    }
    return pid;
}

}  // namespace

std::vector<JobResult> runJobs(const std::vector<Job>& jobs, int parallel, AfterFailure afterFailure,
                               const std::function<void(std::size_t, const JobResult&)>& onDone, int& stopSignal) {
    SignalScope signals;
    std::vector<JobResult> results(jobs.size());
    std::map<pid_t, std::size_t> running;
    std::size_t next = 0;
    bool failed = false;
    int forwarded = 0;
    for (;;) {
        const int sig = gSignal.load();
        if (sig != 0 && forwarded == 0) {
            // A signal sent to the build alone reaches its children too.
            for (const auto& [pid, index] : running) ::kill(pid, sig);
            forwarded = sig;
        }
        while (!failed && sig == 0 && next < jobs.size() && static_cast<int>(running.size()) < std::max(1, parallel)) {
            running[spawn(jobs[next])] = next;
            results[next].started = true;
            ++next;
        }
        if (running.empty()) break;
        int status = 0;
        const pid_t pid = ::waitpid(-1, &status, 0);
        if (pid < 0) {
            if (errno == EINTR) continue;
            throw RuntimeError(std::string("waitpid failed: ") + std::strerror(errno));
        }
        const auto it = running.find(pid);
        if (it == running.end()) continue;
        JobResult& r = results[it->second];
        if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
        if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
        const std::size_t index = it->second;
        running.erase(it);
        if (!r.ok() && afterFailure == AfterFailure::Stop) failed = true;
        onDone(index, r);
    }
    stopSignal = gSignal.load();
    return results;
}

}  // namespace cgem::build
