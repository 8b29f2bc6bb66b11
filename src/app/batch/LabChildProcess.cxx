#include "LabChildProcess.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstring>

extern char** environ;

namespace lablight
{
std::string ChildProcess::start(const std::vector<std::string>& argv, const std::string& out, const std::string& err)
{
  std::vector<char*> words;
  for (const std::string& word : argv)
  {
    words.push_back(const_cast<char*>(word.c_str()));
  }
  words.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  const int error = posix_spawn(&this->Pid, argv[0].c_str(), &actions, &attributes, words.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0)
  {
    this->Pid = -1;
    return argv[0] + ": cannot be started (" + std::strerror(error) + ")";
  }
  return {};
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
  int status = 0;
  ::kill(-this->Pid, SIGKILL);
  waitpid(this->Pid, &status, 0);
  this->Pid = -1;
  return status;
}
}
