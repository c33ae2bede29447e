#pragma once
// One CSV row formatted in place (issue 14): each number by std::to_chars, the shortest text that reads back to the
// same value ([charconv.to.chars]; many times faster than printf's %.17g, which cost more than the frame), each
// field after a comma, the row ended by a newline. Shared by the frame files (csv_writer.hpp) and the recorder's
// topic files.
#include <algorithm>
#include <charconv>
#include <cstring>
#include <string_view>

namespace landsim::sim {

class CsvRow {
 public:
  template <class Number>
  CsvRow& number(Number v) {
    separate();
    p_ = std::to_chars(p_, end_, v).ptr;
    return *this;
  }
  // A text field as it is (the bounded names of the topics: a source, a mode), cut to the room left.
  CsvRow& text(std::string_view t) {
    separate();
    const std::size_t n = std::min(t.size(), static_cast<std::size_t>(end_ - p_));
    std::memcpy(p_, t.data(), n);
    p_ += n;
    return *this;
  }
  // The row with its newline.
  std::string_view line() {
    *p_ = '\n';
    return {row_, static_cast<std::size_t>(p_ - row_) + 1};
  }

 private:
  void separate() {
    if (!first_ && p_ < end_) *p_++ = ',';
    first_ = false;
  }
  char row_[2048];  // far more than any row: some 30 numbers of at most 24 characters
  char* p_ = row_;
  char* const end_ = row_ + sizeof row_ - 1;  // room for the newline
  bool first_ = true;
};

}  // namespace landsim::sim
