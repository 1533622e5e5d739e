#pragma once
// Runs one of the project's programs from a test, as a shell would: its
// exit status and what it printed, or a running child to send signals to.
// Header-only: each app's command-line test includes it.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace marlo::testing {

struct ProgramResult {
  int exit_code = -1;    // -1 when a signal ended it
  int term_signal = 0;   // the signal that ended it, 0 if none
  std::string out, err;  // standard output and error
};

// A started program; its output goes to files read by Wait.
class RunningProgram {
 public:
  RunningProgram(const std::vector<std::string>& argv, const std::filesystem::path& scratch) {
    std::filesystem::create_directories(scratch);
    out_ = scratch / "stdout.txt";
    err_ = scratch / "stderr.txt";
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> args = argv;
    std::vector<char*> pointers;
    for (std::string& a : args) pointers.push_back(a.data());
    pointers.push_back(nullptr);
    const int error = posix_spawn(&pid_, pointers[0], &actions, nullptr, pointers.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) throw std::runtime_error("cannot start " + argv.front());
  }
  ~RunningProgram() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  RunningProgram(const RunningProgram&) = delete;
  RunningProgram& operator=(const RunningProgram&) = delete;

  void Signal(int signal) const { ::kill(pid_, signal); }
  ProgramResult Wait() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    ProgramResult result;
    if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) result.term_signal = WTERMSIG(status);
    result.out = Read(out_);
    result.err = Read(err_);
    return result;
  }

 private:
  static std::string Read(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  pid_t pid_ = -1;
  std::filesystem::path out_, err_;
};

inline ProgramResult RunProgram(const std::vector<std::string>& argv,
                                const std::filesystem::path& scratch) {
  return RunningProgram(argv, scratch).Wait();
}

}  // namespace marlo::testing
