#include "resume_command.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "capacity_check.hpp"
#include "checkpoint.hpp"
#include "landsim/sim/checkpoint_file.hpp"
#include "usage_error.hpp"

namespace landsim::orchestrator {
namespace fs = std::filesystem;

namespace {

std::string run_file(const std::string& out) { return out + "/checkpoints/run.txt"; }

std::string contents(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

void write_run_options(const sim::Scenario& s, const DistributedOptions& o) {
  fs::create_directories(o.out + "/checkpoints");
  sim::CheckpointOut out(run_file(o.out));
  out.text("scenario", fs::absolute(s.file).string());
  out.number("checkpoint_every", o.checkpoint_every);
  out.integer("restart_failed", o.restart_failed);
  out.integer("window", o.window);
  out.number("realtime", o.realtime);
  out.commit();
}

// Every attempt of a distributed run: the first from o.resume_from, then — a service died, restarts are left — every
// service stopped and restarted from the last complete checkpoint (the start when there is none), on a fresh domain.
int run_distributed(const sim::Scenario& s, const DistributedOptions& options) {
  check_capacity(s, options);  // `landsim run` asked already; a campaign's run and a resume ask here
  DistributedOptions o = options;
  if (o.checkpoint_every > 0 && o.resume_from == 0) {
    fs::create_directories(o.out);
    write_run_options(s, o);
  }
  for (int restart = 1;; ++restart) {
    bool died = false;
    const int code = run_attempt(s, o, died);
    if (!died || restart > o.restart_failed) return code;
    o.resume_from = last_complete_checkpoint(o.out);
    prepare_resume(o.out, o.resume_from);
    o.domain = -1;
    std::cerr << "landsim: restarting every service from "
              << (o.resume_from > 0 ? "checkpoint " + std::to_string(o.resume_from) + " (t = " +
                                          std::to_string(static_cast<double>(o.resume_from) * s.frame) + " s)"
                                    : std::string("the start"))
              << " (restart " << restart << " of " << o.restart_failed << ")" << std::endl;
  }
}

int resume(const ResumeOptions& r) {
  if (!fs::exists(run_file(r.run)))
    throw UsageError(r.run + ": not a run started with --checkpoint-every (no " + run_file(r.run) + ")");
  if (fs::exists(r.run + "/summary.json")) throw UsageError(r.run + ": the run has finished (summary.json)");
  sim::CheckpointIn in(run_file(r.run));
  DistributedOptions o;
  o.out = r.run;
  o.quiet = r.quiet;
  const std::string scenario = in.text("scenario");
  o.checkpoint_every = in.number("checkpoint_every");
  o.restart_failed = static_cast<int>(in.integer("restart_failed"));
  o.window = static_cast<long>(in.integer("window"));
  o.realtime = in.number("realtime");
  if (contents(scenario) != contents(r.run + "/scenario.yaml"))
    throw UsageError(scenario + ": changed since the run started (its copy: " + r.run + "/scenario.yaml)");
  const sim::Scenario s = sim::load_scenario(scenario);
  o.resume_from = last_complete_checkpoint(r.run);
  prepare_resume(r.run, o.resume_from);
  std::cerr << "landsim: resuming " << r.run << " from "
            << (o.resume_from > 0 ? "checkpoint " + std::to_string(o.resume_from) : std::string("the start")) << std::endl;
  return run_distributed(s, o);
}

}  // namespace landsim::orchestrator
