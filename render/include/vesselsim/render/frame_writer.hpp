#pragma once
// Writes PNG frames on a background thread while the next frame renders: encoding a 1280x720 frame
// takes about a tenth of rendering it, and the two overlap on a 2-core machine.
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

#include "vesselsim/render/image.hpp"

namespace vesselsim::render {

// Not copyable. Finish() (or the destructor) waits for every queued frame; a write error is rethrown
// from the next Write() or from Finish().
class FrameWriter {
 public:
  explicit FrameWriter(std::size_t max_queued = 3);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  void Write(std::string path, Image image);  // blocks while max_queued frames wait
  void Finish();

 private:
  void Loop();

  std::size_t max_queued_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<std::string, Image>> queue_;
  bool done_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace vesselsim::render
