#include "LabBatchWorker.h"

#include "LabExitCode.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace lablight
{
namespace
{
// Points fd `target` at the file, made empty; false when it cannot be opened.
bool redirect(int target, const std::string& path)
{
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0)
  {
    return false;
  }
  dup2(fd, target);
  close(fd);
  return true;
}

void flushAll()
{
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
}
}

std::string workerRequest(const std::vector<std::string>& arguments, const std::string& out, const std::string& err)
{
  return nlohmann::json{ { "arguments", arguments }, { "stdout", out }, { "stderr", err } }.dump() + "\n";
}

int serveCases(const std::function<int(const std::vector<std::string>&)>& runCase)
{
  // The answers go where stdout pointed at the start; stdout itself follows each case.
  FILE* answers = fdopen(dup(STDOUT_FILENO), "w");
  if (!answers)
  {
    return exitcode::badUsage;
  }
  std::string line;
  while (std::getline(std::cin, line))
  {
    const nlohmann::json request = nlohmann::json::parse(line, nullptr, false);
    const auto field = [&](const char* key)
    { return request.is_object() && request.contains(key) ? request[key] : nlohmann::json(); };
    const nlohmann::json arguments = field("arguments");
    const bool allText = arguments.is_array() &&
      std::all_of(arguments.begin(), arguments.end(), [](const nlohmann::json& word) { return word.is_string(); });
    if (!allText || !field("stdout").is_string() || !field("stderr").is_string())
    {
      break; // not the batch's: the worker ends, and the batch sees it gone
    }
    flushAll();
    int code = exitcode::badInput;
    if (redirect(STDOUT_FILENO, field("stdout")) && redirect(STDERR_FILENO, field("stderr")))
    {
      code = runCase(arguments.get<std::vector<std::string>>());
    }
    flushAll();
    std::fprintf(answers, "exit %d\n", code);
    std::fflush(answers);
  }
  std::fclose(answers);
  return std::cin.eof() ? exitcode::done : exitcode::badUsage;
}
}
