#include "tools/drogue/plotting.h"

#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <utility>
#include <iostream>
#include <vector>

#ifndef DROGUE_SCRIPTS_DIR
#define DROGUE_SCRIPTS_DIR "scripts"
#endif

extern char** environ;

namespace drogue::tools {
namespace {

constexpr int kCommandNotFound = 127;  // as a shell reports an interpreter that does not exist
/// The line PlotJob::Draw sends a script started with --when-ready.
constexpr char kDrawLine[] = "draw\n";

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) {
    if (ch == '\'') {
      q += "'\\''";
    } else {
      q += ch;
    }
  }
  return q + "'";
}

/// The exit status of a waited-for child, or -1 when it did not exit normally.
int ExitStatus(int raw) {
  if (!WIFEXITED(raw)) return -1;
  return WEXITSTATUS(raw);
}

std::string ScriptPath(const std::string& script) {
  const char* script_env = std::getenv("DROGUE_PLOT_SCRIPT");
  return script_env != nullptr && *script_env != '\0' ? std::string(script_env)
                                                      : std::string(DROGUE_SCRIPTS_DIR) + "/" + script;
}

std::vector<std::string> Candidates(const std::string& requested) {
  if (!requested.empty()) return {requested};
  const char* env = std::getenv("DROGUE_PYTHON");
  if (env != nullptr && *env != '\0') return {env};
  return {"/usr/bin/python3", "python3"};
}

/// A started script: its pid (-1 when it could not start: `status` then says why, 127 for
/// an interpreter not found) and, with `when_ready`, our end of its standard input.
struct Started {
  pid_t pid = -1;
  int to_script = -1;
  int status = 0;
};

/// Starts `python` `path` `dir` [--when-ready] (PATH searched as a shell would). A candidate
/// with a next one after it is told so: a missing matplotlib is then no message of its own
/// (the scripts read DROGUE_PLOT_CANDIDATE).
Started Start(const std::string& python, const std::string& path, const std::string& dir,
              bool has_next, bool when_ready) {
  std::vector<std::string> args = {python, path, dir};
  if (when_ready) args.push_back("--when-ready");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "DROGUE_PLOT_CANDIDATE=", 22) != 0) env_strings.emplace_back(*e);
  }
  if (has_next) env_strings.emplace_back("DROGUE_PLOT_CANDIDATE=1");
  std::vector<char*> envp;
  for (std::string& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);

  Started s;
  // A socket, not a pipe: our write of "draw" to a script that already exited (no
  // matplotlib) must fail with EPIPE, not kill the command with SIGPIPE (MSG_NOSIGNAL).
  int fds[2] = {-1, -1};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (when_ready) {
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
      posix_spawn_file_actions_destroy(&actions);
      s.status = -1;
      return s;
    }
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDIN_FILENO);
  }
  std::cout.flush();  // the script's own output follows ours
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (when_ready) close(fds[1]);
  if (rc != 0) {
    if (when_ready) close(fds[0]);
    s.status = (rc == ENOENT || rc == EACCES || rc == ENOTDIR) ? kCommandNotFound : -1;
    return s;
  }
  s.pid = pid;
  s.to_script = when_ready ? fds[0] : -1;
  return s;
}

/// Waits for a started script: its exit status (-1 if it did not exit normally).
int Wait(pid_t pid) {
  int raw = 0;
  while (waitpid(pid, &raw, 0) == -1) {
    if (errno != EINTR) return -1;
  }
  return ExitStatus(raw);
}

/// The outcome of a script's status, or none (-2) when the next candidate should be tried.
int OutcomeOf(int status) {
  if (status == 0) return static_cast<int>(PlotOutcome::kDrawn);
  if (status == kCommandNotFound || status == kPlotNoMatplotlibStatus) return -2;
  return static_cast<int>(PlotOutcome::kFailed);
}

/// Candidates from `first` on, each started and waited for in turn.
PlotOutcome DrawFrom(const std::vector<std::string>& candidates, std::size_t first,
                     const std::string& path, const std::string& dir, std::string* command) {
  for (std::size_t i = first; i < candidates.size(); ++i) {
    *command = Quote(candidates[i]) + " " + Quote(path) + " " + Quote(dir);
    const Started s = Start(candidates[i], path, dir, i + 1 < candidates.size(), false);
    const int outcome = OutcomeOf(s.pid == -1 ? s.status : Wait(s.pid));
    if (outcome != -2) return static_cast<PlotOutcome>(outcome);
  }
  return PlotOutcome::kNoBackend;
}

}  // namespace

PlotOutcome DrawPlots(const std::string& requested, const std::string& script,
                      const std::string& dir, std::string* command) {
  return DrawFrom(Candidates(requested), 0, ScriptPath(script), dir, command);
}

PlotJob::PlotJob(std::string requested, std::string script, std::string dir)
    : requested_(std::move(requested)), script_(std::move(script)), dir_(std::move(dir)) {
  const std::vector<std::string> candidates = Candidates(requested_);
  const Started s = Start(candidates[0], ScriptPath(script_), dir_, candidates.size() > 1, true);
  pid_ = s.pid;
  to_script_ = s.to_script;
  spawn_status_ = s.status;
}

PlotJob::~PlotJob() {
  if (to_script_ != -1) close(to_script_);  // end of input: the script stops, drawing nothing
  if (pid_ != -1) Wait(pid_);
}

PlotOutcome PlotJob::Draw(std::string* command) {
  const std::vector<std::string> candidates = Candidates(requested_);
  const std::string path = ScriptPath(script_);
  *command = Quote(candidates[0]) + " " + Quote(path) + " " + Quote(dir_) + " --when-ready";
  int status = spawn_status_;
  if (pid_ != -1) {
    std::cout.flush();
    // A failed send means the script has already exited: its status says why.
    (void)send(to_script_, kDrawLine, sizeof kDrawLine - 1, MSG_NOSIGNAL);
    close(to_script_);
    to_script_ = -1;
    status = Wait(pid_);
    pid_ = -1;
  }
  const int outcome = OutcomeOf(status);
  if (outcome != -2) return static_cast<PlotOutcome>(outcome);
  return DrawFrom(candidates, 1, path, dir_, command);
}

}  // namespace drogue::tools
