#include "campaign_progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace landsim::orchestrator {

CampaignProgress::CampaignProgress(long total, bool quiet)
    : total_(total), quiet_(quiet || total == 0), terminal_(isatty(STDERR_FILENO) == 1) {}

void CampaignProgress::run_done(bool all_landed) {
  ++done_;
  if (!all_landed) ++not_landed_;
  show();
}

void CampaignProgress::finish() {
  if (quiet_) return;
  if (terminal_) std::fputc('\n', stderr);
}

void CampaignProgress::show() {
  if (quiet_) return;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const long eta = done_ > 0 ? static_cast<long>(wall / static_cast<double>(done_) * static_cast<double>(total_ - done_) + 0.5) : 0;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * done_ / total_);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r[%s] %ld/%ld runs, %ld not all landed, %.0f s, ETA %ld:%02ld ", bar.c_str(), done_, total_,
                 not_landed_, wall, eta / 60, eta % 60);
    std::fflush(stderr);
    return;
  }
  if (done_ < next_line_ && done_ < total_) return;
  next_line_ = done_ + std::max(1L, total_ / 10);
  std::printf("campaign: %ld of %ld runs done, %ld not all landed, %.0f s, ETA %ld s\n", done_, total_, not_landed_, wall,
              eta);
  std::fflush(stdout);
}

}  // namespace landsim::orchestrator
