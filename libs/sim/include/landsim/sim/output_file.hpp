#pragma once
// A file of the run folder (docs/architecture.md "Runs"; issue 12, nothing lost in silence): written through a buffer
// of our own, every write, flush and close checked. A failed one (a full disk, an I/O error) throws WriteError naming
// the file and the system's reason, so the run stops instead of finishing with a cut file.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace landsim::sim {

class WriteError : public std::runtime_error {
 public:
  // "cannot write 'DIR/vehicle_1.csv': No space left on device"; `error` an errno value.
  WriteError(const std::string& file, int error);
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

class OutputFile {
 public:
  // Creates (truncates) path, or with `append` goes on after what it holds (a resumed run: docs/runtime.md
  // "Checkpoint and resume"); throws WriteError if it cannot.
  explicit OutputFile(const std::string& path, bool append = false, std::size_t buffer_bytes = 4 << 20);
  ~OutputFile();  // closes, unchecked: close() first to know
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  template <class... A>
  void print(const char* format, A... a) {
    if (std::fprintf(file_, format, a...) < 0) fail();
  }
  void put(std::string_view text);
  void put(char c);
  void flush();  // what is buffered to the system
  void close();  // flush and close; the file takes no more writes
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail();
  std::string path_;
  std::FILE* file_;
  std::unique_ptr<char[]> buffer_;  // not zeroed: its pages are touched only as the file grows (issue 14)
};

// Writes `text` to path atomically: a temporary file in the same folder, written, synced to the disk and renamed
// over path, the folder synced — path holds either the whole text or what it held before (a summary present
// means its run finished). Throws WriteError.
void write_atomically(const std::string& path, const std::string& text);

}  // namespace landsim::sim
