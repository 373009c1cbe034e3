#include "srpgnc/io/output_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>

#include "srpgnc/io/input_error.hpp"

namespace srpgnc::io {

namespace {

std::string errnoText(int err) { return err != 0 ? std::strerror(err) : "disk full or file too large?"; }

//! Six characters no other writer can guess: a process-wide random stream (seeded once from
//! the kernel, the pid and the clock) behind a lock-free counter.
std::string uniqueSuffix() {
  static const std::uint64_t seed = [] {
    std::random_device rd;
    const auto now = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
    return (static_cast<std::uint64_t>(rd()) << 32) ^ rd() ^ now ^ (static_cast<std::uint64_t>(::getpid()) << 16);
  }();
  static std::atomic<std::uint64_t> counter{0};
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (counter.fetch_add(1) + 1);  // splitmix64
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  static constexpr char kAlphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::string s(6, 'x');
  for (char& ch : s) {
    ch = kAlphabet[z % 62];
    z /= 62;
  }
  return s;
}

//! write(2) of all of `text`, retried on EINTR and short writes; false (errno set) on failure.
bool writeAll(int fd, std::string_view text) noexcept {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

// --- OutputFile ---------------------------------------------------------------------------------

bool writesInPlace(const std::string& path) {
  const auto deviceLike = [](const struct stat& st) { return S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode); };
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return false;
  if (deviceLike(st)) return true;
  const bool systemPath = path.rfind("/dev/", 0) == 0 || path.rfind("/proc/self/fd/", 0) == 0;
  return S_ISLNK(st.st_mode) && systemPath && ::stat(path.c_str(), &st) == 0 && deviceLike(st);
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  struct stat st {};
  if (::lstat(path_.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw OutputError(path_ + ": is a directory");
  if (writesInPlace(path_)) {
    // O_NONBLOCK: a FIFO with no reader fails (ENXIO) instead of blocking the run.
    fd_ = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) throw OutputError(path_ + ": cannot write file (" + std::strerror(errno) + ")");
    ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
    return;
  }
  for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
    temporary_ = path_ + "." + uniqueSuffix() + ".partial";
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ < 0 && errno != EEXIST) {
      const int err = errno;
      throw OutputError(path_ + ": cannot write file (" + temporary_ + ": " + std::strerror(err) + ")");
    }
  }
  if (fd_ < 0) throw OutputError(path_ + ": cannot create a temporary file beside it");
}

OutputFile::~OutputFile() {
  if (fd_ < 0) return;
  ::close(fd_);
  discard();
}

void OutputFile::discard() noexcept {
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
}

void OutputFile::fail(int err) {
  ::close(fd_);
  fd_ = -1;
  discard();
  throw OutputError(path_ + ": write failed (" + errnoText(err) + ")");
}

void OutputFile::write(std::string_view text) {
  if (fd_ < 0) throw OutputError(path_ + ": write after the file was closed");
  if (!writeAll(fd_, text)) fail(errno);
}

void OutputFile::commit() {
  if (fd_ < 0) throw OutputError(path_ + ": committed twice or after a failed write");
  const int closed = ::close(fd_), err = errno;
  fd_ = -1;
  if (closed != 0) {
    discard();
    throw OutputError(path_ + ": write failed (" + errnoText(err) + ")");
  }
  if (temporary_.empty()) return;
  // rename(2) replaces PATH itself (a planted link included), never what a link points to.
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const int renameErr = errno;
    discard();
    throw OutputError(path_ + ": cannot rename " + temporary_ + " (" + std::strerror(renameErr) + ")");
  }
}

// --- AppendFile ---------------------------------------------------------------------------------

AppendFile::AppendFile(const std::string& path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_NOFOLLOW | O_CLOEXEC);
  if (fd_ < 0) throw OutputError(path + ": cannot append to the file (" + std::strerror(errno) + ")");
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw OutputError(path + ": cannot append to the file (not a regular file)");
  }
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

bool AppendFile::append(std::string_view text) noexcept { return fd_ >= 0 && writeAll(fd_, text); }

// --- OutputFolderLock ---------------------------------------------------------------------------

OutputFolderLock::OutputFolderLock(const std::string& dir) : file_(dir + "/" + std::string(kOutputLockName)) {
  // A holder removes the file before it unlocks: after taking the lock, the file must still be
  // the one opened, or another process may lock a new file of the same name (then try again).
  for (int attempt = 0; attempt < 100; ++attempt) {
    fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ < 0) throw OutputError(dir + ": cannot lock the output folder (" + std::strerror(errno) + ")");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK)
        throw OutputError(dir + ": another srpgnc process is writing into this folder (it holds " + file_ +
                          "); wait for it or choose another --out");
      throw OutputError(dir + ": cannot lock the output folder (" + std::strerror(err) + ")");
    }
    struct stat held {
    }, named{};
    if (::fstat(fd_, &held) == 0 && ::lstat(file_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev)
      return;
    ::close(fd_);
    fd_ = -1;
  }
  throw OutputError(dir + ": cannot lock the output folder (its lock file keeps changing)");
}

OutputFolderLock::~OutputFolderLock() {
  if (fd_ < 0) return;
  ::unlink(file_.c_str());
  ::close(fd_);
}

}  // namespace srpgnc::io
