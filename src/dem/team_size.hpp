// The OpenMP team size of the DEM loop, chosen by measurement: on a shared machine a team as large as
// the core count can run 20-100x slower than one thread (a descheduled thread stalls every barrier), so
// the loop times windows of steps with the full team and with one thread and keeps the faster,
// re-trying the other now and then. Results do not depend on the team size (fixed-order reductions).
#pragma once

#include <chrono>

namespace tpdnet::dem {

class TeamSize {
 public:
  explicit TeamSize(int max_threads) : max_(max_threads < 1 ? 1 : max_threads), current_(max_) {}

  int threads() const { return current_; }

  // Call once per step; every `window` steps it times the window and may change the team size.
  void step() {
    if (max_ == 1 || ++steps_ < window) return;
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - window_start_).count();
    window_start_ = now;
    steps_ = 0;
    window_done(seconds);
  }

  // The decision after a window of `seconds` at threads() (step() calls it; public for tests).
  void window_done(double seconds) {
    if (max_ == 1) return;
    if (skip_next_) {  // the first window after a change pays for waking the team: not representative
      skip_next_ = false;
      return;
    }
    double& mine = current_ == 1 ? single_s_ : full_s_;
    mine = seconds;
    if (trial_) {  // a trial window is over: keep the faster of the two
      trial_ = false;
      switch_to(full_s_ <= single_s_ ? max_ : 1);
    } else if (full_s_ < 0.0 || single_s_ < 0.0 || ++windows_since_trial_ >= retry_windows) {
      windows_since_trial_ = 0;
      trial_ = true;
      switch_to(current_ == 1 ? max_ : 1);
    }
  }

 private:
  static constexpr long window = 200;        // steps per timed window
  static constexpr long retry_windows = 40;  // windows between trials of the other size
  void switch_to(int threads) {
    if (threads != current_) skip_next_ = trial_;
    current_ = threads;
  }
  int max_, current_;
  long steps_ = 0, windows_since_trial_ = 0;
  bool trial_ = false, skip_next_ = false;
  double full_s_ = -1.0, single_s_ = -1.0;
  std::chrono::steady_clock::time_point window_start_ = std::chrono::steady_clock::now();
};

}  // namespace tpdnet::dem
