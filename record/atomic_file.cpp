#include "vesselsim/record/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "vesselsim/base/unique_name.hpp"

namespace vesselsim::record {

WriteError::WriteError(const std::string& path, const std::string& cause)
    : std::runtime_error("cannot write '" + path + "': " + cause), path_(path) {}

void WriteFileChecked(const std::string& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw WriteError(path, std::strerror(errno));
  const auto fail = [&](int error) {
    ::close(fd);
    ::unlink(path.c_str());
    throw WriteError(path, std::strerror(error));
  };
  for (std::size_t done = 0; done < content.size();) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(path.c_str());
    throw WriteError(path, std::strerror(error));
  }
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::string hidden = ".";  // a dot-file, so a crashed run's leftover never looks like output
  hidden += target.filename().string();
  hidden += ".tmp" + base::UniqueSuffix();
  const fs::path temporary = target.parent_path() / hidden;
  WriteFileChecked(temporary.string(), content);
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw WriteError(path, "cannot rename " + temporary.string() + " onto it: " + ec.message());
  }
}

}  // namespace vesselsim::record
