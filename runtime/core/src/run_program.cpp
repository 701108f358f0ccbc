#include "kinegen/core/internal/run_program.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>

#include "kinegen/core/internal/interrupt_cleanup.hpp"

extern char** environ;

namespace kinegen {

int run_program(const std::vector<std::string>& argv, const std::filesystem::path& output, const std::filesystem::path& directory) {
  if (argv.empty()) return -1;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, output.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  if (!directory.empty()) posix_spawn_file_actions_addchdir_np(&actions, directory.c_str());
  // Its own process group, so that stopping it (interrupt_cleanup.hpp) stops what it runs too.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = 0;
  int started = 0;
  {
    // Started and recorded in one step to the interrupt handler; the child starts with the mask of before.
    const SignalsHeld held;
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK);
    posix_spawnattr_setsigmask(&attributes, &held.previous());
    started = posix_spawnp(&pid, args[0], &actions, &attributes, args.data(), environ);
    if (started == 0) set_interrupted_child(pid);  // an interrupted run stops it too
  }
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (started != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      set_interrupted_child(0);
      return -1;
    }
  }
  set_interrupted_child(0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace kinegen
