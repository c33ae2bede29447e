#pragma once
// A campaign's progress (issue 13): a bar with the ETA redrawn on a terminal, plain lines every tenth otherwise.
#include <chrono>
#include <string>

namespace landsim::orchestrator {

class CampaignProgress {
 public:
  CampaignProgress(long total, bool quiet);
  void run_done(bool all_landed);  // one run finished
  void finish();                   // the last line
 private:
  void show();
  long total_, done_ = 0, not_landed_ = 0, next_line_ = 0;
  bool quiet_, terminal_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace landsim::orchestrator
