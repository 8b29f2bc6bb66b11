#include "LabChildProcess.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstring>

extern char** environ;

namespace lablight
{
pid_t spawnInGroup(const std::vector<std::string>& argv, int stdio, const std::string& out, const std::string& err,
  std::string& why)
{
  std::vector<char*> words;
  for (const std::string& word : argv)
  {
    words.push_back(const_cast<char*>(word.c_str()));
  }
  words.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (stdio >= 0)
  {
    posix_spawn_file_actions_adddup2(&actions, stdio, 0);
    posix_spawn_file_actions_adddup2(&actions, stdio, 1);
  }
  else
  {
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  }
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0].c_str(), &actions, &attributes, words.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0)
  {
    why = argv[0] + ": cannot be started (" + std::strerror(error) + ")";
    return -1;
  }
  return pid;
}

int killGroup(pid_t pid)
{
  int status = 0;
  ::kill(-pid, SIGKILL);
  waitpid(pid, &status, 0);
  return status;
}

std::string ChildProcess::start(const CaseCommand& command)
{
  std::vector<std::string> argv{ command.program };
  argv.insert(argv.end(), command.arguments.begin(), command.arguments.end());
  std::string why;
  this->Pid = spawnInGroup(argv, -1, command.out, command.err, why);
  return why;
}

std::optional<int> ChildProcess::poll()
{
  int status = 0;
  if (this->Pid < 0 || waitpid(this->Pid, &status, WNOHANG) != this->Pid)
  {
    return std::nullopt;
  }
  this->Pid = -1;
  return status;
}

int ChildProcess::kill()
{
  const int status = killGroup(this->Pid);
  this->Pid = -1;
  return status;
}
}
