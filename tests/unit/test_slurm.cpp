// The pieces of `nappe study --executor slurm` that need no cluster (solver/harness/slurm_*,
// run/output_lock (the one lock of a run folder), study_spec's [slurm]); the executor itself is tested on a real
// single-node cluster by tests/slurm/slurm_study.sh.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "harness/slurm_scheduler.hpp"
#include "harness/study_spec.hpp"
#include "run/output_lock.hpp"

namespace {

using namespace nappe::harness;
namespace fs = std::filesystem;

std::string identity(const std::string& s) { return s; }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("nappe_test_slurm_" + std::to_string(::getpid())) / name;
  fs::create_directories(d);
  return d;
}

TEST(Slurm, SacctLinesByTask) {
  const auto s = slurm::parse_sacct(
      "12_0|COMPLETED|0:0\n12_1|CANCELLED by 0|0:15\n12_2|FAILED|4:0\n13_0|FAILED|1:0\n12|PENDING|0:0\n", "12");
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.at(0).state, "COMPLETED");
  EXPECT_EQ(s.at(0).exit_code, 0);
  EXPECT_EQ(s.at(1).state, "CANCELLED");
  EXPECT_EQ(s.at(1).exit_code, 128 + 15);  // a signal ended it
  EXPECT_EQ(s.at(2).exit_code, 4);
}

TEST(Slurm, ScontrolLinesByTask) {  // as Slurm 22.05 writes them (shortened)
  const auto s = slurm::parse_scontrol(
      "JobId=1 ArrayJobId=1 ArrayTaskId=2 JobName=wrap Nice=0 JobState=COMPLETED Reason=None Restarts=0 ExitCode=0:0 "
      "RunTime=00:00:02\n"
      "JobId=2 ArrayJobId=1 ArrayTaskId=0 JobName=wrap JobState=FAILED Reason=NonZeroExitCode ExitCode=5:0 "
      "RunTime=00:00:02\n");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.at(2).state, "COMPLETED");
  EXPECT_EQ(s.at(0).state, "FAILED");
  EXPECT_EQ(s.at(0).exit_code, 5);
}

TEST(Slurm, ShellQuote) { EXPECT_EQ(slurm::shell_quote("/a b/it's"), "'/a b/it'\\''s'"); }

TEST(Slurm, ValueFormats) {
  for (const char* t : {"30", "30:00", "02:00:00", "1-12", "1-12:00", "1-12:00:00"})
    EXPECT_EQ(slurm_value_error("time", t), "") << t;
  for (const char* t : {"1 hour", "", "2h", "1:2:3:4"}) EXPECT_NE(slurm_value_error("time", t), "") << t;
  EXPECT_EQ(slurm_value_error("mem", "4G"), "");
  EXPECT_NE(slurm_value_error("mem", "4 GB"), "");
  EXPECT_NE(slurm_value_error("partition", "a\n#SBATCH --x"), "");  // never a second #SBATCH line
}

TEST(Slurm, StudyFileTable) {
  const fs::path d = scratch("spec");
  std::ofstream(d / "case.toml") << "name = \"x\"\n";
  const auto write = [&](const std::string& slurm) {
    std::ofstream(d / "study.toml") << "case = \"case.toml\"\n[[axis]]\nparameter = \"dx\"\nvalues = [0.1]\n[slurm]\n"
                                    << slurm;
    return (d / "study.toml").string();
  };
  const StudySpec s =
      load_study(write("partition = \"compute\"\ntime = \"02:00:00\"\nmem = \"4G\"\ncpus_per_task = 4\n"), &identity);
  EXPECT_EQ(s.slurm.partition, "compute");
  EXPECT_EQ(s.slurm.time, "02:00:00");
  EXPECT_EQ(s.slurm.mem, "4G");
  EXPECT_EQ(s.slurm.cpus_per_task, 4);
  EXPECT_THROW(load_study(write("time = \"soon\"\n"), &identity), StudyError);
  EXPECT_THROW(load_study(write("cpus_per_task = 0\n"), &identity), StudyError);
  try {
    load_study(write("gpus = 1\n"), &identity);
    FAIL() << "an unknown key was accepted";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'slurm.gpus': unknown key"), std::string::npos) << e.what();
  }
}

// The one lock of a run folder (run/output_lock): DIR/.nappe.lock, exclusive between two open
// files, released with the holder's descriptor.
TEST(RunFolder, LockExcludesASecondHolder) {
  const std::string folder = (scratch("lock") / "run-0123").string();
  {
    nappe::OutputLock first = nappe::lock_run_folder(folder, false);
    ASSERT_TRUE(first.held());
    EXPECT_TRUE(nappe::run_folder_in_use(folder));
    std::string who;
    nappe::OutputLock second = nappe::lock_run_folder(folder, false, &who);  // another open file: refused
    EXPECT_FALSE(second.held());
  }
  EXPECT_FALSE(nappe::run_folder_in_use(folder));
  nappe::OutputLock again = nappe::lock_run_folder(folder, false);  // released with the first one's descriptor
  EXPECT_TRUE(again.held());
  EXPECT_TRUE(fs::is_regular_file(fs::path(folder) / ".nappe.lock"));
}

// Class 3 of issue 28: a symlink or a hard link planted as the lock is refused, its target untouched.
TEST(RunFolder, LockFollowsNoPlantedLink) {
  const fs::path d = scratch("planted");
  const fs::path target = d / "precious.txt";
  std::ofstream(target) << "keep me\n";
  for (const char* kind : {"symlink", "hardlink"}) {
    const fs::path run = d / kind;
    fs::create_directories(run);
    if (std::string(kind) == "symlink") fs::create_symlink(target, run / ".nappe.lock");
    else fs::create_hard_link(target, run / ".nappe.lock");
    EXPECT_THROW(nappe::lock_run_folder(run.string(), false), std::runtime_error) << kind;
    std::ifstream in(target);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "keep me\n") << kind;
  }
}

// --force and a study's rerun move the earlier files into .previous (one earlier run kept).
TEST(RunFolder, MoveAsideKeepsOneEarlierRun) {
  const fs::path d = scratch("aside");
  std::ofstream(d / "summary.json") << "first\n";
  std::ofstream(d / "run.log") << "log\n";
  EXPECT_EQ(nappe::move_aside(d.string(), {"run.log"}), std::vector<std::string>{"summary.json"});
  EXPECT_TRUE(fs::exists(d / ".previous" / "summary.json"));
  EXPECT_TRUE(fs::exists(d / "run.log"));
  std::ofstream(d / "probes.csv") << "second\n";
  EXPECT_EQ(nappe::move_aside(d.string(), {}), (std::vector<std::string>{"probes.csv", "run.log"}));
  EXPECT_FALSE(fs::exists(d / ".previous" / "summary.json"));  // the run before the earlier one
  EXPECT_TRUE(fs::exists(d / ".previous" / "probes.csv"));
  EXPECT_TRUE(nappe::move_aside(d.string(), {}).empty());  // nothing to move: .previous stays
  EXPECT_TRUE(fs::exists(d / ".previous" / "probes.csv"));
}

}  // namespace
