#include "vesselsim/record/streamed_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "vesselsim/record/atomic_file.hpp"

namespace vesselsim::record {

StreamedFile::StreamedFile(const std::string& path) : path_(path), fd_(::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644)) {
  if (fd_ < 0) throw WriteError(path, std::strerror(errno));
  buffer_.reserve(kBlock + (kBlock >> 4));
}

StreamedFile::~StreamedFile() {
  if (fd_ >= 0) ::close(fd_);
}

StreamedFile::StreamedFile(StreamedFile&& other) noexcept : path_(std::move(other.path_)), buffer_(std::move(other.buffer_)), fd_(other.fd_) {
  other.fd_ = -1;
}

void StreamedFile::Append(std::string_view text) {
  if (buffer_.size() + text.size() < kBlock) {
    buffer_.append(text);
    return;
  }
  WriteOut(buffer_);
  buffer_.clear();
  WriteOut(text);  // a large text goes out as it is, not through a copy in the buffer
}

void StreamedFile::Flushed() {
  if (buffer_.size() < kBlock) return;
  WriteOut(buffer_);
  buffer_.clear();
}

void StreamedFile::WriteOut(std::string_view text) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw WriteError(path_, std::strerror(n < 0 ? errno : ENOSPC));
    done += static_cast<std::size_t>(n);
  }
}

void StreamedFile::Close() {
  WriteOut(buffer_);
  buffer_.clear();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw WriteError(path_, std::strerror(errno));
}

}  // namespace vesselsim::record
