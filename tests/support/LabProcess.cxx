#include "LabProcess.h"

#include "LabTestSupport.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace labtest
{
namespace
{
std::string slurp(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(path.c_str());
  return text.str();
}
}

Run runLablight(
  const std::vector<std::string>& arguments, const std::map<std::string, std::optional<std::string>>& environment)
{
  std::vector<std::string> variables;
  for (char** v = environ; *v; ++v)
  {
    const std::string entry(*v);
    if (!environment.count(entry.substr(0, entry.find('='))))
    {
      variables.push_back(entry);
    }
  }
  for (const auto& [name, value] : environment)
  {
    if (value)
    {
      variables.push_back(name + "=" + *value);
    }
  }
  const std::string program = binaryPath("bin/lablight");
  std::vector<std::string> words{ program };
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words)
  {
    argv.push_back(word.data());
  }
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (std::string& variable : variables)
  {
    envp.push_back(variable.data());
  }
  envp.push_back(nullptr);

  char errName[] = "/tmp/lablight-test-err.XXXXXX";
  char outName[] = "/tmp/lablight-test-out.XXXXXX";
  const int errFd = mkstemp(errName);
  const int outFd = mkstemp(outName);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, errFd, 2);
  posix_spawn_file_actions_adddup2(&actions, outFd, 1);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close(errFd);
  close(outFd);
  if (spawned != 0)
  {
    throw std::runtime_error("cannot start " + program);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  Run run;
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.err = slurp(errName);
  run.out = slurp(outName);
  return run;
}
}
