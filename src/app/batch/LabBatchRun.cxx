#include "LabBatchRun.h"

#include "LabChildProcess.h"
#include "LabWorkerProcess.h"

#include <sys/wait.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <regex>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace lablight
{
namespace
{
std::string slurp(const fs::path& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The last line lablight printed on stderr, without its "lablight: ".
std::string lastLine(const std::string& text)
{
  std::istringstream in(text);
  std::string line;
  std::string last;
  while (std::getline(in, line))
  {
    if (!line.empty())
    {
      last = line;
    }
  }
  return last.rfind("lablight: ", 0) == 0 ? last.substr(10) : last;
}

struct Running
{
  size_t index;
  CaseProcess* process;
  Clock::time_point start;
};

class CaseRun
{
public:
  CaseRun(const BatchCase& item, const BatchSettings& settings)
    : Item(item)
    , Settings(settings)
    , Folder(fs::path(settings.reportDir) / "cases" / item.name)
  {
  }

  // The case's command line: the batch's options, then the case's (a later option wins).
  CaseCommand command() const
  {
    CaseCommand command{ this->Settings.program, this->backend(), { this->Item.input, "--backend", this->backend() },
      (this->Folder / "stdout.txt").string(), (this->Folder / "stderr.txt").string() };
    std::vector<std::string>& words = command.arguments;
    words.insert(words.end(), this->Item.options.begin(), this->Item.options.end());
    if (this->Settings.updateBaselines)
    {
      words.insert(words.end(), { "--output", this->Item.baseline });
      return command;
    }
    words.insert(words.end(), { "--output", (this->Folder / "render.png").string() });
    if (!this->baselineMissing())
    {
      words.insert(words.end(), { "--reference", this->Item.baseline, "--reference-metric", this->Item.metric });
      if (this->Item.threshold)
      {
        std::ostringstream threshold;
        threshold << std::setprecision(17) << *this->Item.threshold;
        words.insert(words.end(), { "--reference-threshold", threshold.str() });
      }
      if (this->Item.tolerance)
      {
        words.insert(words.end(), { "--reference-tolerance", std::to_string(*this->Item.tolerance) });
      }
    }
    return command;
  }

  std::string start(CaseProcess& process)
  {
    std::error_code error;
    fs::remove_all(this->Folder, error); // nothing left of an earlier run
    for (const fs::path& folder :
      { this->Folder, this->Settings.updateBaselines ? fs::path(this->Item.baseline).parent_path() : fs::path() })
    {
      if (!folder.empty() && !fs::create_directories(folder, error) && error)
      {
        return folder.string() + ": cannot be made (" + error.message() + ")";
      }
    }
    return process.start(this->command());
  }

  CaseResult finish(int status, bool timedOut, double seconds) const
  {
    CaseResult result;
    result.seconds = seconds;
    result.backend = this->backend();
    const std::string err = lastLine(slurp(this->Folder / "stderr.txt"));
    std::smatch score;
    const std::string out = slurp(this->Folder / "stdout.txt");
    if (std::regex_search(out, score, std::regex(R"(reference error (\S+) \(threshold (\S+)\))")))
    {
      result.score = std::stod(score[1]);
      result.threshold = std::stod(score[2]);
    }
    if (timedOut)
    {
      result.status = "timeout";
      std::ostringstream why;
      why << "killed after its timeout of " << this->Item.timeout << " s";
      result.error = why.str();
    }
    else if (WIFSIGNALED(status))
    {
      result.status = "crash";
      result.error = std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
        strsignal(WTERMSIG(status)) + ")" + (err.empty() ? "" : ": " + err);
    }
    else if (WEXITSTATUS(status) == 0 && this->Settings.updateBaselines)
    {
      result.status = "updated";
    }
    else if (WEXITSTATUS(status) == 0 && this->baselineMissing())
    {
      result.status = "fail";
      result.error = this->Item.baseline + ": no baseline; look at the render, and keep it with --update-baselines";
    }
    else if (WEXITSTATUS(status) == 0)
    {
      result.status = "pass";
    }
    else
    {
      result.status = WEXITSTATUS(status) == 4 ? "fail" : "error";
      result.error = err.empty() ? "exit code " + std::to_string(WEXITSTATUS(status)) : err;
    }
    this->keepImages(result);
    return result;
  }

private:
  // The backend the case renders on: its options' last --backend, else the manifest's, else the batch's.
  std::string backend() const
  {
    std::string backend = this->Item.backend.empty() ? this->Settings.backend : this->Item.backend;
    const std::vector<std::string>& options = this->Item.options;
    for (size_t i = 0; i < options.size(); ++i)
    {
      if (options[i] == "--backend" && i + 1 < options.size())
      {
        backend = options[i + 1];
      }
      else if (options[i].rfind("--backend=", 0) == 0)
      {
        backend = options[i].substr(10);
      }
    }
    return backend;
  }
  bool baselineMissing() const
  {
    std::error_code error;
    return !fs::exists(this->Item.baseline, error);
  }

  // The images the report shows, the baseline copied in so that the folder stands alone.
  void keepImages(CaseResult& result) const
  {
    std::error_code error;
    const fs::path relative = fs::path("cases") / this->Item.name;
    if (!this->baselineMissing() &&
      fs::copy_file(this->Item.baseline, this->Folder / "baseline.png", fs::copy_options::overwrite_existing, error))
    {
      result.baseline = (relative / "baseline.png").string();
    }
    for (const auto& [file, field] :
      { std::pair{ "render.png", &result.render }, { "render.diff.png", &result.difference } })
    {
      if (fs::exists(this->Folder / file, error))
      {
        *field = (relative / file).string();
      }
    }
  }

  const BatchCase& Item;
  const BatchSettings& Settings;
  fs::path Folder;
};
}

bool passed(const CaseResult& result)
{
  return result.status == "pass" || result.status == "updated";
}

std::vector<CaseResult> runCases(const Manifest& manifest, const BatchSettings& settings)
{
  std::vector<CaseResult> results(manifest.cases.size());
  std::vector<CaseRun> runs;
  for (const BatchCase& item : manifest.cases)
  {
    runs.emplace_back(item, settings);
  }
  const auto done = [&](size_t index, CaseResult result)
  {
    if (!settings.quiet)
    {
      std::cout << std::left << std::setw(8) << result.status << manifest.cases[index].name << " ("
                << std::setprecision(3) << result.seconds << " s)" << (result.error.empty() ? "" : ": " + result.error)
                << std::endl;
    }
    results[index] = std::move(result);
  };
  // Per job, a new process for each case or one worker that renders case after case.
  std::vector<std::unique_ptr<CaseProcess>> processes;
  std::vector<CaseProcess*> idle;
  for (int i = 0; i < settings.jobs; ++i)
  {
    processes.push_back(settings.processPerCase ? std::unique_ptr<CaseProcess>(std::make_unique<ChildProcess>())
                                                : std::make_unique<WorkerProcess>());
    idle.push_back(processes.back().get());
  }
  std::vector<Running> running;
  size_t next = 0;
  while (next < runs.size() || !running.empty())
  {
    while (!idle.empty() && next < runs.size())
    {
      Running started{ next++, idle.back(), Clock::now() };
      if (std::string why = runs[started.index].start(*started.process); !why.empty())
      {
        done(started.index, CaseResult{ "error", why, {}, {}, 0, {}, {}, {}, {} });
        continue;
      }
      idle.pop_back();
      running.push_back(started);
    }
    for (auto it = running.begin(); it != running.end();)
    {
      const double seconds = std::chrono::duration<double>(Clock::now() - it->start).count();
      std::optional<int> status = it->process->poll();
      const bool late = !status && seconds > manifest.cases[it->index].timeout;
      if (late)
      {
        status = it->process->kill();
      }
      if (!status)
      {
        ++it;
        continue;
      }
      idle.push_back(it->process);
      done(it->index, runs[it->index].finish(*status, late, seconds));
      it = running.erase(it);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return results;
}
}
