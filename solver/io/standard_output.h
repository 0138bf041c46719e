// Standard output checked as a file is: a short write, a full disk or a closed descriptor
// is an error with its cause, not exit 0 over a cut CSV (`walk-solve > full/o.csv`,
// `walk-solve >&-`). A reader that goes away (`| head`) ends the program by SIGPIPE, quietly
// and non-zero, as coreutils do.
#pragma once

#include <array>
#include <streambuf>
#include <string_view>

namespace walk {

// std::cout's buffer while a CheckedStandardOutput lives: written with write(2), keeping the
// first error's errno (stdio's buffer loses it by the time a flush reports the failure).
// On a terminal each line goes out as it ends, as stdio's would.
class StandardOutputBuffer final : public std::streambuf {
 public:
  StandardOutputBuffer();
  int error() const { return error_; }  // errno of the first failed write; 0 while none

 protected:
  int_type overflow(int_type ch) override;
  std::streamsize xsputn(const char* text, std::streamsize count) override;
  int sync() override;

 private:
  bool drain();
  bool write_all(std::string_view text);

  std::array<char, 1 << 16> buffer_{};
  int error_ = 0;
  bool line_buffered_;
};

// Routes std::cout through a StandardOutputBuffer for the program's run (guarded_main), and
// back when it ends.
class CheckedStandardOutput {
 public:
  CheckedStandardOutput();
  ~CheckedStandardOutput();
  CheckedStandardOutput(const CheckedStandardOutput&) = delete;
  CheckedStandardOutput& operator=(const CheckedStandardOutput&) = delete;

 private:
  StandardOutputBuffer buffer_;
  std::streambuf* previous_;
};

// Writes all of `text` to standard output, after what std::cout holds; throws InputError
// "standard output: CAUSE" when the system takes less.
void write_standard_output(std::string_view text);

// Hands what std::cout and stdout still hold to the system; throws InputError as above when
// that, or an earlier write through them, failed.
void flush_standard_output();

}  // namespace walk
