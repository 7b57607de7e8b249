#include "progress_line.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace vesselsim::app {

std::string Duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[48];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  } else if (s >= 60) {
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld s", s);
  }
  return text;
}

ProgressLine::ProgressLine(std::ostream& err, std::string what, std::string unit, bool enabled)
    : err_(err), what_(std::move(what)), unit_(std::move(unit)), shown_(enabled && ::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

ProgressLine::~ProgressLine() { Clear(); }

void ProgressLine::Clear() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_) err_ << "\r\033[K" << std::flush;  // back to the line's start, erased
  drawn_ = false;
}

void ProgressLine::Update(double done, double total) {
  if (!shown_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < std::chrono::milliseconds(100) && done < total) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double share = total > 0 ? std::min(1.0, done / total) : 0.0;
  char line[200];
  int n = unit_ == "s" ? std::snprintf(line, sizeof line, "  %s: t %.1f of %.1f s (%.0f %%)", what_.c_str(), done, total, 100 * share)
                       : std::snprintf(line, sizeof line, "  %s: %.0f of %.0f %s (%.0f %%)", what_.c_str(), done, total, unit_.c_str(), 100 * share);
  std::string text(line, static_cast<std::size_t>(std::max(0, n)));
  if (unit_ == "s" && wall > 0) {
    std::snprintf(line, sizeof line, ", %.1fx real time", done / wall);
    text += line;
  }
  if (share > 0 && share < 1) text += ", ETA " + Duration(wall * (1 - share) / share);
  err_ << "\r" << text << "\033[K" << std::flush;
  drawn_ = true;
}

}  // namespace vesselsim::app
