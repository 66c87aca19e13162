#include "interpreter/session/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace clyde::interp {

using Clock = std::chrono::steady_clock;

ProgressBar::ProgressBar(double t0, double t1, const char* what)
    : t0_(t0), t1_(t1), what_(what), terminal_(isatty(STDERR_FILENO) != 0), start_(Clock::now()), last_(start_) {}

ProgressBar::~ProgressBar() {
  if (shown_) std::fprintf(stderr, "\r%72s\r", "");
}

void ProgressBar::update(double t) {
  if (!terminal_) return;
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < 0.5 || std::chrono::duration<double>(now - last_).count() < 0.1) return;
  last_ = now;
  shown_ = true;
  const double done = std::clamp((t - t0_) / (t1_ - t0_), 0.0, 1.0);
  const int width = 30, filled = static_cast<int>(done * width);
  std::string bar(static_cast<size_t>(filled), '=');
  bar.resize(width, ' ');
  const double left = done > 0 ? elapsed * (1 - done) / done : 0;
  std::fprintf(stderr, "\r[%s] %s = %-10.4g %5.1f s, %5.1f s left ", bar.c_str(), what_, t, elapsed, left);
  std::fflush(stderr);
}

}  // namespace clyde::interp
