#include "vesselsim/render/frame_writer.hpp"

namespace vesselsim::render {

FrameWriter::FrameWriter(std::size_t max_queued) : max_queued_(max_queued), thread_([this] { Loop(); }) {}

FrameWriter::~FrameWriter() {
  try {
    Finish();
  } catch (...) {  // a destructor must not throw; Finish() reports errors to callers that ask
  }
}

void FrameWriter::Write(std::string path, Image image) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < max_queued_ || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.emplace_back(std::move(path), std::move(image));
  changed_.notify_all();
}

void FrameWriter::Finish() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_ = true;
    changed_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
  if (error_) {
    const std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void FrameWriter::Loop() {
  for (;;) {
    std::pair<std::string, Image> item;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return !queue_.empty() || done_; });
      if (queue_.empty()) return;
      item = std::move(queue_.front());
      queue_.pop_front();
      changed_.notify_all();
    }
    try {
      WritePng(item.first, item.second);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
      changed_.notify_all();
      return;
    }
  }
}

}  // namespace vesselsim::render
