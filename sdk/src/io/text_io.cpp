// text_io.cpp — bounded reading, checked and atomic writing of text files (rlw/io/text_io.hpp).
// POSIX calls, so that every failure has its errno and nothing is buffered out of sight.
#include "rlw/io/text_io.hpp"

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <istream>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rlw/core/printable_text.hpp"

namespace rlw {
namespace {

std::string reason(int error_number) { return std::strerror(error_number); }

Error ioError(std::string_view what, const std::string& path, std::string_view doing, int error_number) {
  return Error::format(ErrorKind::kIo, "{} '{}': cannot {}: {}", what, printableText(path), doing,
                       reason(error_number));
}

// Writes all of `content` to `fd`; errno of the failure otherwise (ENOSPC for a short write that
// the system does not explain).
int writeAll(int fd, std::string_view content) {
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return ENOSPC;
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

// The directory a path lies in ("." for a bare name) and its last component.
std::pair<std::string, std::string> splitPath(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return {".", path};
  return {slash == 0 ? std::string("/") : path.substr(0, slash), path.substr(slash + 1)};
}

// A name beside `target` that no other writer uses: the process id and a counter, created with
// O_EXCL (a leftover of a crashed run with the same name is skipped).
int createTemporary(const std::string& target, std::string& temporary) {
  static std::atomic<unsigned> counter{0};
  const auto [directory, name] = splitPath(target);
  for (int attempt = 0; attempt < 100; ++attempt) {
    temporary = fmt::format("{}/.{}.{}.{}.tmp", directory, name, static_cast<long>(::getpid()), counter++);
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  errno = EEXIST;
  return -1;
}

Status writeInPlace(const std::string& path, std::string_view content, std::string_view what) {
  int fd = -1;
  do {
    fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  } while (fd < 0 && errno == EINTR);
  if (fd < 0) return ioError(what, path, "open it for writing", errno);
  const int written = writeAll(fd, content);
  const int closed = ::close(fd) == 0 ? 0 : errno;
  if (written != 0) return ioError(what, path, "write it", written);
  if (closed != 0 && closed != EINTR) return ioError(what, path, "close it", closed);
  return {};
}

}  // namespace

Result<std::string> readTextFile(const std::string& path, std::size_t max_bytes, std::string_view what) {
  int fd = -1;
  do {
    fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  } while (fd < 0 && errno == EINTR);
  if (fd < 0) return ioError(what, path, "open it", errno);
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    return Error::format(ErrorKind::kIo, "{} '{}' is a directory; give a file", what, printableText(path));
  }
  std::string text;
  std::vector<char> buffer(65536);
  for (;;) {
    const std::size_t room = max_bytes + 1 - text.size();  // one byte more tells "too large"
    const ssize_t n = ::read(fd, buffer.data(), std::min(buffer.size(), room));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error_number = errno;
      ::close(fd);
      return ioError(what, path, "read it", error_number);
    }
    if (n == 0) break;
    text.append(buffer.data(), static_cast<std::size_t>(n));
    if (text.size() > max_bytes) {
      ::close(fd);
      return Error::format(ErrorKind::kInvalidArgument, "{} '{}' is larger than {} bytes, the most it may be",
                           what, printableText(path), max_bytes);
    }
  }
  ::close(fd);
  return text;
}

Result<bool> readBoundedLine(std::istream& in, std::string& line, std::size_t max_bytes) {
  line.clear();
  if (!in.good()) {
    if (in.bad()) return Error(ErrorKind::kIo, "cannot read the input");
    return false;
  }
  // std::istream::getline stores at most count − 1 characters and sets failbit when the line is
  // longer: room for max_bytes + 1 tells a line that is too long from one that just fits.
  line.resize(max_bytes + 2);
  in.getline(line.data(), static_cast<std::streamsize>(line.size()));
  const auto extracted = static_cast<std::size_t>(in.gcount());
  if (in.bad()) {
    line.clear();
    return Error(ErrorKind::kIo, "cannot read the input");
  }
  if (in.fail() && extracted == 0) {  // the end of the input
    line.clear();
    return false;
  }
  const bool newline = !in.fail() && !in.eof();  // the '\n' was extracted (and not stored)
  const std::size_t stored = newline ? extracted - 1 : extracted;
  if (stored > max_bytes) {
    line.clear();
    in.setstate(std::ios::failbit);
    return Error::format(ErrorKind::kInvalidArgument, "a line is longer than {} bytes, the most a line may be",
                         max_bytes);
  }
  line.resize(stored);
  return true;
}

Status writeTextFile(const std::string& path, std::string_view content, std::string_view what) {
  if (path.empty()) return Error::format(ErrorKind::kIo, "{}: the file name is empty", what);
  std::string target = path;
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists) {
    if (S_ISDIR(st.st_mode)) {
      return Error::format(ErrorKind::kIo, "{} '{}' is a directory; give a file", what, printableText(path));
    }
    if (!S_ISREG(st.st_mode)) return writeInPlace(path, content, what);
    // Replace the file a symbolic link points to, not the link.
    if (char* resolved = ::realpath(path.c_str(), nullptr)) {
      target = resolved;
      std::free(resolved);  // NOLINT(cppcoreguidelines-no-malloc): realpath's buffer
    }
  }
  std::string temporary;
  const int fd = createTemporary(target, temporary);
  if (fd < 0) return ioError(what, path, "create a temporary file beside it", errno);
  const auto fail = [&](std::string_view doing, int error_number) -> Status {
    ::unlink(temporary.c_str());
    return ioError(what, path, doing, error_number);
  };
  if (exists && ::fchmod(fd, st.st_mode & 07777) != 0) {
    const int error_number = errno;
    ::close(fd);
    return fail("keep its permissions", error_number);
  }
  if (const int written = writeAll(fd, content); written != 0) {
    ::close(fd);
    return fail("write it", written);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) {  // EINVAL: a file system without fsync (nothing to flush)
    const int error_number = errno;
    ::close(fd);
    return fail("flush it to the disk", error_number);
  }
  if (::close(fd) != 0 && errno != EINTR) return fail("close it", errno);
  if (::rename(temporary.c_str(), target.c_str()) != 0) return fail("rename the temporary file over it", errno);
  return {};
}

Status checkWritable(const std::string& path, std::string_view what) {
  if (path.empty()) return Error::format(ErrorKind::kIo, "{}: the file name is empty", what);
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      return Error::format(ErrorKind::kIo, "{} '{}' is a directory; give a file", what, printableText(path));
    }
    if (!S_ISREG(st.st_mode)) return ::access(path.c_str(), W_OK) == 0 ? Status{} : ioError(what, path, "write it", errno);
  }
  std::string target = path;
  if (char* resolved = ::realpath(path.c_str(), nullptr)) {
    target = resolved;
    std::free(resolved);  // NOLINT(cppcoreguidelines-no-malloc): realpath's buffer
  }
  const std::string directory = splitPath(target).first;
  struct stat dir {};
  if (::stat(directory.c_str(), &dir) != 0) {
    return Error::format(ErrorKind::kIo, "{} '{}': cannot write it: its directory '{}' does not exist", what,
                         printableText(path), printableText(directory));
  }
  if (!S_ISDIR(dir.st_mode)) {
    return Error::format(ErrorKind::kIo, "{} '{}': cannot write it: '{}' is not a directory", what,
                         printableText(path), printableText(directory));
  }
  if (::access(directory.c_str(), W_OK) != 0) {
    return Error::format(ErrorKind::kIo, "{} '{}': cannot write in its directory '{}': {}", what,
                         printableText(path), printableText(directory), reason(errno));
  }
  return {};
}

Status checkReadable(const std::string& path, std::string_view what) {
  if (path.empty()) return Error::format(ErrorKind::kIo, "{}: the file name is empty", what);
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return ioError(what, path, "open it", errno);
  if (S_ISDIR(st.st_mode)) {
    return Error::format(ErrorKind::kIo, "{} '{}' is a directory; give a file", what, printableText(path));
  }
  if (::access(path.c_str(), R_OK) != 0) return ioError(what, path, "read it", errno);
  return {};
}

bool isSpecialFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa {};
  struct stat sb {};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0) {
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  }
  std::error_code ignored;
  const std::filesystem::path pa = std::filesystem::absolute(a, ignored).lexically_normal();
  const std::filesystem::path pb = std::filesystem::absolute(b, ignored).lexically_normal();
  return pa == pb;
}

}  // namespace rlw
