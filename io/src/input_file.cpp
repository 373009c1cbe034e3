#include "srpgnc/io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "srpgnc/io/input_error.hpp"

namespace srpgnc::io {

namespace {
const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}
}  // namespace

std::string inputFileProblem(const std::string& path) {
  if (path.empty()) return "is empty";
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return errno == ENOENT ? "does not exist" : std::string("cannot be opened (") + std::strerror(errno) + ")";
  }
  if (!S_ISREG(st.st_mode)) return "is " + std::string(kindOf(st.st_mode)) + ", not a regular file";
  return "";
}

std::string readInputFile(const std::string& path, std::size_t maxBytes) {
  if (path.empty()) throw InputError("(empty path): cannot open file: the path is empty");
  struct stat st {};
  // stat, not open: a FIFO without a writer would block open() for ever. A symlink loop or an
  // over-long name is an error of the input (ELOOP, ENAMETOOLONG), like a missing file.
  if (::stat(path.c_str(), &st) != 0) throw InputError(path + ": cannot open file (" + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": is " + std::string(kindOf(st.st_mode)) + ", not a regular file");
  if (static_cast<unsigned long long>(st.st_size) > maxBytes) {
    throw InputError(path + ": " + std::to_string(st.st_size) + " bytes, more than the " + std::to_string(maxBytes) +
                     " bytes such a file may hold");
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": cannot open file (" + std::strerror(errno) + ")");
  std::string text;
  text.resize(static_cast<std::size_t>(st.st_size) + 1);  // one byte more: a file that grew is seen
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw InputError(path + ": read error (" + std::strerror(err) + ")");
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (got > maxBytes) throw InputError(path + ": grew past " + std::to_string(maxBytes) + " bytes while it was read");
  text.resize(got);
  std::size_t lineStart = 0, lineNo = 1;
  for (std::size_t k = 0; k <= text.size(); ++k) {
    if (k == text.size() || text[k] == '\n') {
      if (k - lineStart > kMaxLineBytes) {
        throw InputError(path + ":" + std::to_string(lineNo) + ": a line of " + std::to_string(k - lineStart) +
                         " bytes, longer than the " + std::to_string(kMaxLineBytes) + " an input line may hold");
      }
      lineStart = k + 1;
      ++lineNo;
    }
  }
  return text;
}

}  // namespace srpgnc::io
