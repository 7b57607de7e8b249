#pragma once
// A file written as it grows (issue #11: a run's log goes to disk as the run goes, so memory stays
// flat for any duration): appended text is buffered and written in large blocks, every write and the
// close checked.
#include <string>
#include <string_view>

namespace vesselsim::record {

// Move-only: it owns the file descriptor. A file not closed by Close() (an exception on the way) is
// closed by the destructor, errors then ignored.
class StreamedFile {
 public:
  // Creates or truncates `path`. Throws WriteError (atomic_file.hpp) naming it and the cause.
  explicit StreamedFile(const std::string& path);
  ~StreamedFile();
  StreamedFile(StreamedFile&& other) noexcept;
  StreamedFile& operator=(StreamedFile&&) = delete;
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;

  // Appends; writes the buffer out once it would hold kBlock bytes. Throws WriteError.
  void Append(std::string_view text);
  std::string& buffer() { return buffer_; }  // to append to in place; Flushed() after
  void Flushed();                            // writes the buffer out if it is full
  // Writes what is buffered and closes the file. Throws WriteError.
  void Close();

  static constexpr std::size_t kBlock = 1 << 20;  // [bytes] 1 MiB

 private:
  void WriteOut(std::string_view text);
  std::string path_, buffer_;
  int fd_ = -1;
};

}  // namespace vesselsim::record
