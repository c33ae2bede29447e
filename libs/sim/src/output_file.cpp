#include "landsim/sim/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace landsim::sim {

WriteError::WriteError(const std::string& file, int error)
    : std::runtime_error("cannot write '" + file + "': " + std::strerror(error)), file_(file) {}

OutputFile::OutputFile(const std::string& path, bool append, std::size_t buffer_bytes)
    : path_(path),
      file_(std::fopen(path.c_str(), append ? "a" : "w")),
      buffer_(std::make_unique_for_overwrite<char[]>(buffer_bytes)) {
  if (!file_) throw WriteError(path, errno);
  std::setvbuf(file_, buffer_.get(), _IOFBF, buffer_bytes);
}

OutputFile::~OutputFile() {
  if (file_) std::fclose(file_);
}

void OutputFile::fail() {
  const int error = errno ? errno : EIO;
  throw WriteError(path_, error);
}

void OutputFile::put(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail();
}

void OutputFile::put(char c) {
  if (std::fputc(c, file_) == EOF) fail();
}

void OutputFile::flush() {
  errno = 0;
  if (std::fflush(file_) != 0 || std::ferror(file_)) fail();
}

void OutputFile::close() {
  flush();
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) fail();
}

namespace {

// Every byte of text to fd (a write may take part of it).
bool write_all(int fd, const std::string& text) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

void write_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  errno = 0;
  const std::string temporary = (target.parent_path() / ("." + target.filename().string() + ".partial")).string();
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw WriteError(temporary, errno);
  if (!write_all(fd, text) || ::fsync(fd) != 0) {
    const int error = errno ? errno : EIO;
    ::close(fd);
    ::unlink(temporary.c_str());
    throw WriteError(path, error);
  }
  if (::close(fd) != 0 || ::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw WriteError(path, error);
  }
  // The rename itself reaches the disk with the folder's entry.
  const std::string folder = target.parent_path().empty() ? "." : target.parent_path().string();
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace landsim::sim
