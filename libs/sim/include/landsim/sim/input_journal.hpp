#pragma once
// A control source's inputs, in the order it consumed them (docs/runtime.md "Checkpoint and resume"): the source's
// state at a checkpoint is the journal's length then, and restoring it is replaying the journal up to that length
// through freshly built sources — exact (every double as its 8 bytes) whatever the controllers hold inside. The
// journal is appended as the run goes (no memory grows), flushed at each checkpoint.
#include <cstdio>
#include <string>
#include <vector>

#include "landsim/sim/control_inputs.hpp"

namespace landsim::sim {

struct JournalEntry {
  int vehicle = 1;
  ControlInputs inputs;
};

class InputJournal {
 public:
  // Opens `path` for appending from byte `keep` on (the rest is cut: what followed the checkpoint restored).
  InputJournal(const std::string& path, long keep);
  ~InputJournal();
  InputJournal(const InputJournal&) = delete;
  InputJournal& operator=(const InputJournal&) = delete;

  void append(int vehicle, const ControlInputs& in);
  // Everything appended is in the file, on the disk; returns the journal's length in bytes.
  long flush();

 private:
  std::string path_;
  std::FILE* file_;
  long length_;
  bool failed_ = false;
};

// The entries of the first `length` bytes of a journal (an InputError naming the file when it is shorter).
std::vector<JournalEntry> read_journal(const std::string& path, long length);

}  // namespace landsim::sim
