// The batch runner on a stand-in for lablight (a shell script that matches, mismatches,
// crashes, hangs or sleeps as its input's name says): statuses, scores, the timeout that
// kills a case's whole process group, and -j running cases at once.
#include "LabBatchRun.h"
#include "LabTestSupport.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace
{
class BatchRun : public testing::Test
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
      << "case \"$1\" in\n"
      << "  *crash*) kill -SEGV $$ ;;\n"
      << "  *hang*) sleep 60 & echo $! > " << (this->Folder / "sleep.pid") << "; wait ;;\n"
      << "  *slow*) sleep 1 ;;\n"
      << "  *fail*) echo 'reference error 0.5 (threshold 0.1): MISMATCH'\n"
      << "    echo 'lablight: b.png: the render differs' >&2; exit 4 ;;\n"
      << "  *bad*) echo 'lablight: warning: first' >&2\n"
      << "    echo 'lablight: bad.obj: line 1: not an OBJ' >&2; exit 1 ;;\n"
      << "esac\n"
      << "echo 'reference error 0 (threshold 0.001): match'\n";
    fs::permissions(this->Settings.program, fs::perms::owner_all);
    std::ofstream(this->Folder / "b.png") << "a baseline";
    this->Settings.reportDir = (this->Folder / "report").string();
    this->Settings.quiet = true;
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
}

TEST_F(BatchRun, EachOutcomeHasItsStatusScoreAndLine)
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

TEST_F(BatchRun, ACaseThatHangsIsKilledWithEverythingItStarted)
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

TEST_F(BatchRun, JobsRunCasesAtOnce)
{
  const lablight::Manifest manifest{ "m.json", { item("slow-1"), item("slow-2") } };
  EXPECT_GE(seconds(manifest), 2.0) << "one at a time";
  this->Settings.jobs = 2;
  EXPECT_LT(seconds(manifest), 1.9) << "both at once";
  EXPECT_EQ(this->Results[1].status, "pass");
}
