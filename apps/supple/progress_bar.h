#pragma once
// A one-line progress bar on stderr: "label [#####.....] 12/40 3.1/s ETA 9s".
#include <chrono>
#include <cstdio>
#include <string>

namespace supple::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, std::size_t total, bool enabled = true)
      : label_(std::move(label)), total_(total), enabled_(enabled), start_(std::chrono::steady_clock::now()) {}
  ~ProgressBar() {
    if (enabled_ && shown_) std::fputc('\n', stderr);
  }
  void update(std::size_t done, const std::string& note = "") {
    if (!enabled_) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = s > 0 ? done / s : 0;
    const int width = 30, fill = total_ ? int(width * done / total_) : width;
    std::fprintf(stderr, "\r%s [%s%s] %zu/%zu %.1f/s ETA %.0fs %s", label_.c_str(), std::string(fill, '#').c_str(),
                 std::string(width - fill, '.').c_str(), done, total_, rate,
                 rate > 0 ? (total_ - done) / rate : 0.0, note.c_str());
    std::fflush(stderr);
    shown_ = true;
  }

 private:
  std::string label_;
  std::size_t total_;
  bool enabled_, shown_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace supple::cli
