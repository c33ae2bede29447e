// `landsim campaign --slurm`'s scripts and their submission (services/orchestrator/campaign/campaign_slurm.hpp, issue 13,
// docs/campaigns.md "On Slurm"): what the array's tasks and the collect job run, word for word as the shell reads
// them; sbatch's job ids and failures. A fake `sbatch` on PATH stands for Slurm (the real one: test_campaign_slurm).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "campaign_slurm.hpp"

using landsim::orchestrator::array_script;
using landsim::orchestrator::collect_script;
using landsim::orchestrator::SlurmCampaign;
using landsim::orchestrator::submit_to_slurm;

namespace {

std::string fresh_dir(const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() / ("landsim-slurm-" + std::to_string(getpid()) + "-" + tag);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_program(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  std::filesystem::permissions(path, std::filesystem::perms::owner_all);
}

SlurmCampaign campaign(const std::string& dir) {
  SlurmCampaign c;
  c.campaign_file = "/data/campaigns/test_40_runs.yaml";
  c.out_dir = dir;
  c.landsim = "/opt/landsim/bin/landsim";
  c.array_size = 4;
  c.overrides = {"atmosphere.wind.speed=7 m/s", "name=it's"};
  return c;
}

// PATH with `folder` first, for the test's life.
struct PathFirst {
  std::string old = std::getenv("PATH") ? std::getenv("PATH") : "";
  explicit PathFirst(const std::string& folder) { setenv("PATH", (folder + ":" + old).c_str(), 1); }
  ~PathFirst() { setenv("PATH", old.c_str(), 1); }
};

TEST(CampaignSlurm, ArrayScriptHasTheOptionsAndTheShareOfItsTask) {
  EXPECT_EQ(array_script(campaign("/scratch/c1")),
            "#!/bin/bash\n"
            "# Written by `landsim campaign --slurm` (docs/campaigns.md \"On Slurm\"): task T of the array runs the "
            "campaign's runs i with i % 4 == T.\n"
            "#SBATCH --job-name=landsim-test_40_runs\n"
            "#SBATCH --array=0-3\n"
            "#SBATCH --output=/scratch/c1/slurm/%x-%A_%a.out\n"
            "#SBATCH --cpus-per-task=1\n"
            "#SBATCH --chdir=/scratch/c1\n"
            "exec '/opt/landsim/bin/landsim' campaign '/data/campaigns/test_40_runs.yaml' --out '/scratch/c1' "
            "--share \"${SLURM_ARRAY_TASK_ID}/4\" --quiet --set 'atmosphere.wind.speed=7 m/s' --set 'name=it'\\''s' "
            "--parallel \"${SLURM_CPUS_PER_TASK:-1}\"\n");
}

TEST(CampaignSlurm, CollectScriptCollectsTheFolder) {
  EXPECT_EQ(collect_script(campaign("/scratch/c1")),
            "#!/bin/bash\n"
            "# Written by `landsim campaign --slurm` (docs/campaigns.md \"On Slurm\"): the table, summary and report, "
            "once the array is over.\n"
            "#SBATCH --job-name=landsim-test_40_runs-collect\n"
            "#SBATCH --output=/scratch/c1/slurm/%x-%j.out\n"
            "#SBATCH --cpus-per-task=1\n"
            "#SBATCH --chdir=/scratch/c1\n"
            "exec '/opt/landsim/bin/landsim' campaign --collect '/scratch/c1'\n");
}

// The shell gives landsim exactly the words meant, the task's id in --share, the overrides whole.
TEST(CampaignSlurm, TheShellPassesEveryWordWhole) {
  const std::string dir = fresh_dir("words");
  const std::string fake = dir + "/fake landsim";  // a blank in the program's path
  write_program(fake, "#!/bin/sh\nfor a in \"$@\"; do printf '%s\\n' \"$a\"; done > \"$(dirname \"$0\")/args\"\n");
  SlurmCampaign c = campaign(dir);
  c.landsim = fake;
  c.overrides.push_back("pilot.gain=$HOME `x` \"q\"");
  c.task_options = {"--runs", "12", "--parallel", "3", "--distributed"};
  std::ofstream(dir + "/array.sbatch") << array_script(c);
  ASSERT_EQ(std::system(("SLURM_ARRAY_TASK_ID=2 bash " + dir + "/array.sbatch").c_str()), 0);
  std::vector<std::string> args;
  std::istringstream in(read(dir + "/args"));
  for (std::string l; std::getline(in, l);) args.push_back(l);
  EXPECT_EQ(args, (std::vector<std::string>{"campaign", "/data/campaigns/test_40_runs.yaml", "--out", dir, "--share",
                                            "2/4", "--quiet", "--set", "atmosphere.wind.speed=7 m/s", "--set",
                                            "name=it's", "--set", "pilot.gain=$HOME `x` \"q\"", "--runs", "12",
                                            "--parallel", "3", "--distributed"}));

  // Without --parallel, a task flies as many runs at a time as the CPUs Slurm gave it.
  c.task_options.clear();
  std::ofstream(dir + "/array.sbatch") << array_script(c);
  ASSERT_EQ(std::system(("SLURM_ARRAY_TASK_ID=0 SLURM_CPUS_PER_TASK=2 bash " + dir + "/array.sbatch").c_str()), 0);
  const std::string words = read(dir + "/args");
  EXPECT_EQ(words.substr(words.size() - 13), "--parallel\n2\n") << words;
  std::filesystem::remove_all(dir);
}

TEST(CampaignSlurm, RefusesAFolderAnSbatchLineCannotCarryAndAnEmptyArray) {
  for (const std::string dir : {"/scratch/my campaign", "/scratch/100%", "/scratch/it's"}) {
    EXPECT_THROW(array_script(campaign(dir)), std::invalid_argument) << dir;
    EXPECT_THROW(collect_script(campaign(dir)), std::invalid_argument) << dir;
  }
  SlurmCampaign c = campaign("/scratch/c1");
  c.array_size = 0;
  try {
    array_script(c);
    FAIL() << "an array of 0 tasks accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--array-size"), std::string::npos) << e.what();
  }
}

// The array is submitted first; the collect job depends on its id (afterany), whatever sbatch adds after ';'.
TEST(CampaignSlurm, SubmitsTheArrayThenTheCollectJobAfterIt) {
  const std::string dir = fresh_dir("submit");
  write_program(dir + "/sbatch",
                "#!/bin/sh\necho \"$*\" >> \"$(dirname \"$0\")/calls\"\n"
                "n=$(wc -l < \"$(dirname \"$0\")/calls\")\necho \"$((40 + n));landsimtest\"\n");
  PathFirst path(dir);
  const auto s = submit_to_slurm(campaign(dir + "/out"));
  EXPECT_EQ(s.array_job, "41");
  EXPECT_EQ(s.collect_job, "42");
  EXPECT_EQ(read(dir + "/calls"), "--parsable " + dir + "/out/slurm/array.sbatch\n--parsable --dependency=afterany:41 " +
                                      dir + "/out/slurm/collect.sbatch\n");
  EXPECT_EQ(read(dir + "/out/slurm/array.sbatch"), array_script(campaign(dir + "/out")));
  EXPECT_EQ(read(dir + "/out/slurm/collect.sbatch"), collect_script(campaign(dir + "/out")));
  std::filesystem::remove_all(dir);
}

TEST(CampaignSlurm, AFailedSbatchThrowsWithItsMessage) {
  const std::string dir = fresh_dir("fails");
  write_program(dir + "/sbatch", "#!/bin/sh\necho 'sbatch: error: invalid partition specified: gpu' >&2\nexit 1\n");
  PathFirst path(dir);
  try {
    submit_to_slurm(campaign(dir + "/out"));
    FAIL() << "a failed sbatch accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("invalid partition specified: gpu"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("array.sbatch"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// The array went in, the collect job not: the message says which job runs and how to collect by hand.
TEST(CampaignSlurm, ARefusedCollectJobNamesTheArrayJob) {
  const std::string dir = fresh_dir("refused");
  write_program(dir + "/sbatch",
                "#!/bin/sh\ncase \"$*\" in *--dependency*) echo 'sbatch: error: Job dependency problem' >&2; exit 1;; esac\n"
                "echo 77\n");
  PathFirst path(dir);
  try {
    submit_to_slurm(campaign(dir + "/out"));
    FAIL() << "a refused collect job accepted";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Job dependency problem"), std::string::npos) << what;
    EXPECT_NE(what.find("the array is job 77"), std::string::npos) << what;
    EXPECT_NE(what.find("landsim campaign --collect " + dir + "/out"), std::string::npos) << what;
  }
  std::filesystem::remove_all(dir);
}

TEST(CampaignSlurm, NoSbatchOnPathIsNamed) {
  const std::string dir = fresh_dir("none");
  PathFirst path(dir);
  setenv("PATH", dir.c_str(), 1);  // nothing but an empty folder
  try {
    submit_to_slurm(campaign(dir + "/out"));
    FAIL() << "no sbatch, yet submitted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot start sbatch"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
