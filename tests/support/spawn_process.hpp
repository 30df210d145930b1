#pragma once
// Starting a command as a real child process (posix_spawn, not through a shell) with its output
// in a log file: for tests that must signal, race or time the child, which shell() cannot.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <string>
#include <vector>

extern char** environ;

namespace wvbi::test {

// Starts argv[0] (a path) with `extra_env` ("NAME=value") added to this process's environment,
// stdout and stderr to `log`. Returns the pid, or -1 if it could not be started.
inline pid_t spawn_logged(const std::vector<std::string>& argv, const std::string& log,
                          const std::vector<std::string>& extra_env = {}) {
  std::vector<std::string> args_text(argv);
  std::vector<char*> args;
  for (auto& a : args_text) args.push_back(a.data());
  args.push_back(nullptr);
  std::vector<std::string> env_text(extra_env);
  for (char** e = environ; *e; ++e) env_text.emplace_back(*e);
  std::vector<char*> env;
  for (auto& e : env_text) env.push_back(e.data());
  env.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

struct Timing {
  double wall = 0, cpu = 0;  // s; cpu = the child's user + system time (wait4)
  int status = -1;           // exit status, 128 + signal if killed, -1 if not started
};

// Runs argv to completion as spawn_logged() starts it; the child's own times.
inline Timing run_timed(const std::vector<std::string>& argv,
                        const std::vector<std::string>& extra_env, const std::string& log) {
  Timing t;
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = spawn_logged(argv, log, extra_env);
  if (pid < 0) return t;
  int status = 0;
  rusage u{};
  if (wait4(pid, &status, 0, &u) != pid) return t;
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.cpu = static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
          1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  t.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return t;
}

}  // namespace wvbi::test
