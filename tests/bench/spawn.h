#pragma once

/// @file
/// The benchmark drivers' way to run `mocam run` and read what it prints as it runs.

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace mocam::bench {

/// Starts `args` (args[0] found through PATH if it has no '/') with its stdout and stderr on a
/// pipe, killed if this process dies. Returns its pid; `*read_fd` receives the pipe's read end.
/// Throws std::runtime_error if the pipe or the fork fails.
inline pid_t SpawnWithOutputPipe(const std::vector<std::string>& args, int* read_fd) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    dup2(fds[1], 1);
    dup2(fds[1], 2);
    close(fds[0]);
    close(fds[1]);
    std::vector<char*> argv;
    for (const auto& x : args) argv.push_back(const_cast<char*>(x.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    std::perror("execvp");
    _exit(127);
  }
  close(fds[1]);
  *read_fd = fds[0];
  return pid;
}

}  // namespace mocam::bench
