// The batch runner on a stand-in for lablight (a shell script that matches, mismatches,
// crashes, hangs or sleeps as its input's name says, run as a process per case or as a
// batch worker that reads case after case): statuses, scores, the timeout that kills a
// case's whole process group, -j running cases at once, and workers replaced only when a
// case ends them.
#include "LabBatchRun.h"
#include "LabTestSupport.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace
{
// The case's field of a worker's request line (paths and names hold no quotes here).
std::string field(const std::string& pattern)
{
  return "$(printf '%s' \"$line\" | sed 's/" + pattern + "/\\1/')";
}

class BatchStandIn : public testing::Test
{
protected:
  void SetUp() override
  {
    this->Folder = labtest::binaryPath("tests/out/batch-run");
    fs::remove_all(this->Folder);
    fs::create_directories(this->Folder);
    this->Settings.program = (this->Folder / "stand-in.sh").string();
    std::ofstream(this->Settings.program)
      << "#!/bin/sh\n"
      << "one() {\n"
      << "case \"$1\" in\n"
      << "  *crash*) kill -SEGV $$ ;;\n"
      << "  *hang*) sleep 60 & echo $! > " << (this->Folder / "sleep.pid") << "; wait ;;\n"
      << "  *slow*) log=" << this->Folder.string() << "/$(basename \"$1\" .json).times\n"
      << "    date +%s.%N > \"$log\"; sleep 1; date +%s.%N >> \"$log\" ;;\n"
      << "  *fail*) echo 'reference error 0.5 (threshold 0.1): MISMATCH'\n"
      << "    echo 'lablight: b.png: the render differs' >&2; exit 4 ;;\n"
      << "  *bad*) echo 'lablight: warning: first' >&2\n"
      << "    echo 'lablight: bad.obj: line 1: not an OBJ' >&2; exit 1 ;;\n"
      << "esac\n"
      << "echo 'reference error 0 (threshold 0.001): match'\n"
      << "}\n"
      << "if [ \"$1\" = --batch-worker ]; then\n"
      << "  echo \"$3\" >> " << (this->Folder / "workers.txt") << "\n"
      << "  echo 'printed before the first case'\n"
      << "  while read -r line; do\n"
      << "    input=" << field(R"p(^{"arguments":\["\([^"]*\)".*)p") << "\n"
      << "    out=" << field(R"p(.*"stdout":"\([^"]*\)".*)p") << "\n"
      << "    err=" << field(R"p(.*"stderr":"\([^"]*\)".*)p") << "\n"
      << "    (one \"$input\") > \"$out\" 2> \"$err\"\n"
      << "    echo \"exit $?\"\n"
      << "  done\n"
      << "  exit 0\n"
      << "fi\n"
      << "one \"$1\"\n";
    fs::permissions(this->Settings.program, fs::perms::owner_all);
    std::ofstream(this->Folder / "b.png") << "a baseline";
    this->Settings.reportDir = (this->Folder / "report").string();
    this->Settings.quiet = true;
  }

  // The backends of the workers started, in order.
  std::vector<std::string> workers() const
  {
    std::ifstream in(this->Folder / "workers.txt");
    std::vector<std::string> backends;
    for (std::string line; std::getline(in, line);)
    {
      backends.push_back(line);
    }
    return backends;
  }

  lablight::BatchCase item(const std::string& name, double timeout = 30)
  {
    lablight::BatchCase c;
    c.name = name;
    c.input = (this->Folder / (name + ".json")).string();
    c.baseline = (this->Folder / "b.png").string();
    c.timeout = timeout;
    return c;
  }

  double seconds(const lablight::Manifest& manifest)
  {
    const auto start = std::chrono::steady_clock::now();
    this->Results = lablight::runCases(manifest, this->Settings);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  fs::path Folder;
  lablight::BatchSettings Settings;
  std::vector<lablight::CaseResult> Results;
};

// Every test, with a process per case and with workers.
class BatchRun
  : public BatchStandIn
  , public testing::WithParamInterface<bool>
{
protected:
  void SetUp() override
  {
    BatchStandIn::SetUp();
    this->Settings.processPerCase = GetParam();
  }
};

using BatchWorkers = BatchStandIn;
}

TEST_P(BatchRun, EachOutcomeHasItsStatusScoreAndLine)
{
  seconds({ "m.json", { item("pass"), item("fail"), item("bad"), item("crash") } });
  ASSERT_EQ(this->Results.size(), 4u);
  EXPECT_EQ(this->Results[0].status, "pass");
  EXPECT_EQ(this->Results[0].score, 0.0);
  EXPECT_EQ(this->Results[0].threshold, 0.001);
  EXPECT_EQ(this->Results[0].baseline, "cases/pass/baseline.png") << "copied into the report";
  EXPECT_TRUE(fs::is_regular_file(this->Folder / "report/cases/pass/baseline.png"));
  EXPECT_EQ(this->Results[1].status, "fail");
  EXPECT_EQ(this->Results[1].score, 0.5);
  EXPECT_EQ(this->Results[1].threshold, 0.1);
  EXPECT_EQ(this->Results[1].error, "b.png: the render differs");
  EXPECT_EQ(this->Results[2].status, "error");
  EXPECT_EQ(this->Results[2].error, "bad.obj: line 1: not an OBJ") << "the last line, not the warning";
  EXPECT_EQ(this->Results[3].status, "crash");
  EXPECT_EQ(this->Results[3].error, "killed by signal 11 (Segmentation fault)");
  EXPECT_FALSE(lablight::passed(this->Results[3]));
}

TEST_P(BatchRun, ACaseThatHangsIsKilledWithEverythingItStarted)
{
  // 2 s: time for the stand-in to start its sleeper and write its pid on a loaded machine
  // (under the sanitizers 0.3 s was sometimes not), far below the sleeper's 60.
  const double took = seconds({ "m.json", { item("hang", 2), item("pass") } });
  EXPECT_LT(took, 12);
  ASSERT_EQ(this->Results.size(), 2u);
  EXPECT_EQ(this->Results[0].status, "timeout");
  EXPECT_EQ(this->Results[0].error, "killed after its timeout of 2 s");
  EXPECT_EQ(this->Results[1].status, "pass") << "the next case runs as usual";
  std::ifstream pidFile(this->Folder / "sleep.pid");
  pid_t sleeper = 0;
  ASSERT_TRUE(pidFile >> sleeper);
  // Killed: gone, or a zombie where the init that inherited it does not reap (a container).
  std::string stat;
  std::getline(std::ifstream("/proc/" + std::to_string(sleeper) + "/stat"), stat);
  EXPECT_TRUE(stat.empty() || stat.find(") Z ") != std::string::npos) << "the case's own child lives on: " << stat;
}

TEST_P(BatchRun, JobsRunCasesAtOnce)
{
  // Whether the two cases' runs overlapped, from the times each wrote at its start and end
  // (not from the batch's wall time, which a loaded machine stretches).
  const auto overlapped = [this]
  {
    double start[2] = {};
    double end[2] = {};
    for (int i = 0; i < 2; ++i)
    {
      std::ifstream times(this->Folder / ("slow-" + std::to_string(i + 1) + ".times"));
      EXPECT_TRUE(times >> start[i] >> end[i]) << "case " << i + 1 << " wrote its times";
    }
    return start[1] < end[0] && start[0] < end[1];
  };
  const lablight::Manifest manifest{ "m.json", { item("slow-1"), item("slow-2") } };
  seconds(manifest);
  EXPECT_FALSE(overlapped()) << "one at a time";
  this->Settings.jobs = 2;
  seconds(manifest);
  EXPECT_TRUE(overlapped()) << "both at once";
  EXPECT_EQ(this->Results[1].status, "pass");
}

TEST_F(BatchWorkers, AWorkerRendersCaseAfterCaseUntilOneEndsIt)
{
  seconds({ "m.json", { item("pass-1"), item("fail"), item("bad"), item("crash"), item("pass-2") } });
  ASSERT_EQ(this->Results.size(), 5u);
  EXPECT_EQ(this->Results[1].error, "b.png: the render differs") << "each case's own stderr";
  EXPECT_EQ(this->Results[2].error, "bad.obj: line 1: not an OBJ");
  EXPECT_EQ(this->Results[3].status, "crash");
  EXPECT_EQ(this->Results[4].status, "pass") << "a new worker for the case after a crash";
  EXPECT_EQ(workers(), (std::vector<std::string>{ "auto", "auto" }));
}

TEST_F(BatchWorkers, EachBackendHasItsWorker)
{
  lablight::BatchCase osmesa = item("pass-2");
  osmesa.backend = "osmesa";
  lablight::BatchCase optioned = item("pass-3");
  optioned.options = { "--backend", "x" }; // the case's own option is the last word
  seconds({ "m.json", { item("pass-1"), osmesa, optioned, item("pass-4") } });
  for (const lablight::CaseResult& result : this->Results)
  {
    EXPECT_EQ(result.status, "pass");
  }
  EXPECT_EQ(this->Results[2].backend, "x");
  EXPECT_EQ(workers(), (std::vector<std::string>{ "auto", "osmesa", "x", "auto" }));
}

INSTANTIATE_TEST_SUITE_P(, BatchRun, testing::Bool(),
  [](const testing::TestParamInfo<bool>& info) { return info.param ? "ProcessPerCase" : "Workers"; });
