#include "campaign_slurm.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "landsim/sim/output_file.hpp"

namespace landsim::orchestrator {
namespace {

// A word for the shell: single-quoted, a quote inside as '\''.
std::string shell_quoted(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

const std::string& sbatch_path(const std::string& path) {
  check_slurm_folder(path);
  return path;
}

// landsim-<campaign file's stem>, in the letters a job name shows well.
std::string job_name(const SlurmCampaign& c) {
  std::string name = "landsim-" + std::filesystem::path(c.campaign_file).stem().string();
  for (auto& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_' && ch != '.') ch = '_';
  return name;
}

// A batch script: what it does (a comment), its #SBATCH options, its one command.
std::string batch_script(const std::string& what, const std::vector<std::string>& options, const std::string& command) {
  std::string text = "#!/bin/bash\n# Written by `landsim campaign --slurm` (docs/campaigns.md \"On Slurm\"): " + what + "\n";
  for (const auto& o : options) text += "#SBATCH " + o + "\n";
  return text + command + "\n";
}

struct Finished {
  int status = 0;  // the exit code, or 128 + the signal
  std::string out, err;
};

// Runs argv[0] (found on PATH) with argv, capturing stdout and stderr.
Finished run_captured(const std::vector<std::string>& argv) {
  int out_pipe[2], err_pipe[2];
  if (pipe(out_pipe) != 0) throw std::runtime_error("pipe failed: " + std::string(std::strerror(errno)));
  if (pipe(err_pipe) != 0) {
    close(out_pipe[0]);
    close(out_pipe[1]);
    throw std::runtime_error("pipe failed: " + std::string(std::strerror(errno)));
  }
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) close(fd);
    throw std::runtime_error("fork failed: " + std::string(std::strerror(errno)));
  }
  if (pid == 0) {
    dup2(out_pipe[1], 1);
    dup2(err_pipe[1], 2);
    close(out_pipe[0]);
    close(out_pipe[1]);
    close(err_pipe[0]);
    close(err_pipe[1]);
    execvp(args[0], args.data());
    std::fprintf(stderr, "cannot start %s: %s (Slurm's client, Debian package slurm-client, on PATH?)\n", args[0],
                 std::strerror(errno));
    _exit(127);
  }
  close(out_pipe[1]);
  close(err_pipe[1]);
  Finished f;
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* text[2] = {&f.out, &f.err};
  int open_fds = 2;
  while (open_fds > 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      char buffer[4096];
      const ssize_t n = read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        text[i]->append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      }
    }
  }
  for (auto& p : fds)
    if (p.fd >= 0) close(p.fd);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  f.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return f;
}

// `sbatch --parsable [options] script`: the job id ("id" or "id;cluster" on stdout).
std::string sbatch(const std::vector<std::string>& options, const std::string& script) {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  argv.insert(argv.end(), options.begin(), options.end());
  argv.push_back(script);
  const Finished f = run_captured(argv);
  std::string id = f.out.substr(0, f.out.find_first_of(";\n"));
  if (f.status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    std::string err = f.err;
    while (!err.empty() && err.back() == '\n') err.pop_back();
    throw std::runtime_error("sbatch " + script + " failed (exit " + std::to_string(f.status) + "): " +
                             (err.empty() ? "no job id in its output '" + f.out + "'" : err));
  }
  return id;
}

}  // namespace

// sbatch reads an #SBATCH line's options as words, and --output's '%' as a pattern: DIR must be plain.
void check_slurm_folder(const std::string& out_dir) {
  if (out_dir.empty() || out_dir.find_first_of(" \t\n\"'\\%") != std::string::npos)
    throw std::invalid_argument("campaign folder '" + out_dir +
                                "' cannot go on an #SBATCH line (blank, quote, backslash or '%' in it): choose another "
                                "--out for --slurm");
}

std::string array_script(const SlurmCampaign& c) {
  if (c.array_size < 1)
    throw std::invalid_argument("--array-size must be 1 or more, not " + std::to_string(c.array_size));
  const std::string& dir = sbatch_path(c.out_dir);
  const std::string k = std::to_string(c.array_size);
  std::string command = "exec " + shell_quoted(c.landsim) + " campaign " + shell_quoted(c.campaign_file) + " --out " +
                        shell_quoted(dir) + " --share \"${SLURM_ARRAY_TASK_ID}/" + k + "\" --quiet";
  for (const auto& o : c.overrides) command += " --set " + shell_quoted(o);
  for (const auto& o : c.task_options) command += " " + shell_quoted(o);
  // As many runs at a time as the CPUs the task was given, not one per core of the node (a task of a cluster's node
  // shares it with other jobs), unless the submitting command said how many.
  if (std::find(c.task_options.begin(), c.task_options.end(), "--parallel") == c.task_options.end())
    command += " --parallel \"${SLURM_CPUS_PER_TASK:-1}\"";
  return batch_script("task T of the array runs the campaign's runs i with i % " + k + " == T.",
                      {"--job-name=" + job_name(c), "--array=0-" + std::to_string(c.array_size - 1),
                       "--output=" + dir + "/slurm/%x-%A_%a.out", "--cpus-per-task=1", "--chdir=" + dir},
                      command);
}

std::string collect_script(const SlurmCampaign& c) {
  const std::string& dir = sbatch_path(c.out_dir);
  return batch_script("the table, summary and report, once the array is over.",
                      {"--job-name=" + job_name(c) + "-collect", "--output=" + dir + "/slurm/%x-%j.out",
                       "--cpus-per-task=1", "--chdir=" + dir},
                      "exec " + shell_quoted(c.landsim) + " campaign --collect " + shell_quoted(dir));
}

SlurmSubmission submit_to_slurm(const SlurmCampaign& c) {
  const std::string array = array_script(c), collect = collect_script(c);
  const std::string folder = c.out_dir + "/slurm";
  std::filesystem::create_directories(folder);
  sim::write_atomically(folder + "/array.sbatch", array);
  sim::write_atomically(folder + "/collect.sbatch", collect);
  SlurmSubmission s;
  s.array_job = sbatch({}, folder + "/array.sbatch");
  try {
    s.collect_job = sbatch({"--dependency=afterany:" + s.array_job}, folder + "/collect.sbatch");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + "; the array is job " + s.array_job +
                             ": once it is over, `landsim campaign --collect " + c.out_dir + "` collects");
  }
  return s;
}

}  // namespace landsim::orchestrator
