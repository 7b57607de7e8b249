#pragma once
// One updating line on a terminal for long work (issue #11: an 1,800 s mission, a ten-period RAO sweep
// and 250 frames printed nothing until done): how far, what share, the real-time factor of a run, and
// the time left. Nothing where stderr is not a terminal or with -q, so logs and pipes stay clean.
#include <chrono>
#include <mutex>
#include <ostream>
#include <string>

namespace vesselsim::app {

// Not copyable: it owns its line. Update may be called from several threads (rao's periods).
class ProgressLine {
 public:
  // `what` names the work ("run", "rao"); `unit` is what is counted ("s" of simulated time: the line
  // shows the real-time factor; else "periods", "trials"...). Shown only when `enabled` and stderr is a
  // terminal.
  ProgressLine(std::ostream& err, std::string what, std::string unit, bool enabled);
  ~ProgressLine();  // clears the line
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // `done` of `total`; redraws at most ten times a second (always after a Clear).
  void Update(double done, double total);
  // Erases the line, so that other output can be printed where it was.
  void Clear();
  bool shown() const { return shown_; }

 private:
  std::ostream& err_;
  std::string what_, unit_;
  bool shown_;
  std::chrono::steady_clock::time_point start_, last_;
  std::mutex mutex_;
  bool drawn_ = false;
};

// "2 h 05 min", "3 min 20 s", "12 s".
std::string Duration(double seconds);

}  // namespace vesselsim::app
