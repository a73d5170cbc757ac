#pragma once
// Starts the built `granpress` in the background (posix_spawn) so that a test can kill it at a
// chosen moment, as a user's SIGKILL or Ctrl-C would, and then look at what it left behind.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace granpress::test {

class Background {
public:
    Background(const std::vector<std::string>& args, const std::filesystem::path& log) {
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        std::vector<char*> argv{const_cast<char*>(GRANPRESS_BINARY)};
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        const int rc = posix_spawn(&pid_, GRANPRESS_BINARY, &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        if (rc != 0) throw std::runtime_error("posix_spawn of " + std::string(GRANPRESS_BINARY) + " failed");
    }
    Background(const Background&) = delete;
    Background& operator=(const Background&) = delete;
    ~Background() {  // a test that failed half-way leaves no process behind
        if (!done_) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, &status_, 0);
        }
    }

    // Without blocking: has it ended?
    bool finished() {
        if (!done_ && ::waitpid(pid_, &status_, WNOHANG) == pid_) done_ = true;
        return done_;
    }
    void signal(int sig) const { ::kill(pid_, sig); }
    // Blocks until it ends: the exit code, or minus the signal that killed it.
    int wait() {
        if (!done_) {
            ::waitpid(pid_, &status_, 0);
            done_ = true;
        }
        return WIFEXITED(status_) ? WEXITSTATUS(status_) : -WTERMSIG(status_);
    }

private:
    pid_t pid_ = -1;
    int status_ = 0;
    bool done_ = false;
};

// Polls `ready` every 10 ms; false if it did not hold within `timeout_s`.
template <class Ready>
bool wait_until(Ready ready, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!ready()) {
        if (std::chrono::steady_clock::now() > end) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
}

}  // namespace granpress::test
