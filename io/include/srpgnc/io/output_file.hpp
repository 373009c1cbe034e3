#pragma once
//! The one way srpgnc writes an output file (docs/outputs.md, "How files are written"):
//! - OutputFile: a temporary of a unique name beside PATH (`NAME.XXXXXX.partial`), created with
//!   O_CREAT | O_EXCL | O_NOFOLLOW (never an existing file, never through a symbolic link; mode
//!   0666 less the umask), renamed over PATH by commit(). A failed write, or destruction before
//!   commit(), removes the temporary. PATH a character device or a FIFO (/dev/stdout, a pipe) is
//!   written in place instead; a link to anything else is replaced, never followed.
//! - AppendFile: an existing file opened for appending, never through a symbolic link (the
//!   campaign journal).
//! - OutputFolderLock: an exclusive lock on an output folder (`DIR/.srpgnc.lock`, flock): a
//!   second writer into the same folder is refused with OutputError (exit 5).
#include <string>
#include <string_view>

namespace srpgnc::io {

//! Whether an output `path` is written in place rather than through a temporary: a character
//! device or a FIFO (a rename would replace the device node), the path itself or a link the user
//! named under /dev/ or /proc/self/fd/ (/dev/stdout). A link elsewhere (one planted in an output
//! folder) is never followed.
[[nodiscard]] bool writesInPlace(const std::string& path);

class OutputFile {
 public:
  //! Creates the temporary beside `path` (or opens the device); OutputError naming the path.
  explicit OutputFile(std::string path);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();
  //! Writes all of `text`; OutputError naming the path (the temporary removed) when it cannot.
  void write(std::string_view text);
  //! Closes and renames the temporary over the path; OutputError when that fails.
  void commit();

 private:
  void discard() noexcept;  //!< removes the temporary (nothing for a device)
  [[noreturn]] void fail(int err);
  std::string path_;
  std::string temporary_;  //!< empty when writing a device in place
  int fd_ = -1;
};

class AppendFile {
 public:
  //! Opens an existing regular file `path` for appending; OutputError when it is a link, missing
  //! or cannot be opened.
  explicit AppendFile(const std::string& path);
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  ~AppendFile();
  //! Appends `text` in one write where the kernel allows it; false (errno set) on failure.
  [[nodiscard]] bool append(std::string_view text) noexcept;

 private:
  int fd_ = -1;
};

class OutputFolderLock {
 public:
  //! Takes the lock of folder `dir` (which must exist); OutputError naming the folder when
  //! another process holds it.
  explicit OutputFolderLock(const std::string& dir);
  OutputFolderLock(const OutputFolderLock&) = delete;
  OutputFolderLock& operator=(const OutputFolderLock&) = delete;
  //! Removes the lock file and releases the lock.
  ~OutputFolderLock();

 private:
  std::string file_;
  int fd_ = -1;
};

//! The name of the lock file in an output folder.
inline constexpr std::string_view kOutputLockName = ".srpgnc.lock";

}  // namespace srpgnc::io
