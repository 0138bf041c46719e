#include "solver/io/standard_output.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "solver/base/input_error.h"

namespace walk {

StandardOutputBuffer::StandardOutputBuffer() : line_buffered_(isatty(STDOUT_FILENO) == 1) {
  setp(buffer_.data(), buffer_.data() + buffer_.size());
}

StandardOutputBuffer::int_type StandardOutputBuffer::overflow(int_type ch) {
  if (!drain()) return traits_type::eof();
  if (!traits_type::eq_int_type(ch, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(ch);
    pbump(1);
    if (line_buffered_ && traits_type::to_char_type(ch) == '\n' && !drain()) {
      return traits_type::eof();
    }
  }
  return traits_type::not_eof(ch);
}

std::streamsize StandardOutputBuffer::xsputn(const char* text, std::streamsize count) {
  if (count <= epptr() - pptr()) {
    std::memcpy(pptr(), text, static_cast<size_t>(count));
    pbump(static_cast<int>(count));
    const bool line_ended = std::memchr(text, '\n', static_cast<size_t>(count)) != nullptr;
    if (line_buffered_ && line_ended && !drain()) return 0;
    return count;
  }
  // More than the buffer has room for (a whole timeline): written as it is, not copied.
  if (!drain() || !write_all({text, static_cast<size_t>(count)})) return 0;
  return count;
}

int StandardOutputBuffer::sync() {
  return drain() ? 0 : -1;
}

bool StandardOutputBuffer::drain() {
  const bool ok = write_all({pbase(), static_cast<size_t>(pptr() - pbase())});
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  return ok;
}

bool StandardOutputBuffer::write_all(std::string_view text) {
  if (error_ != 0) return false;
  while (!text.empty()) {
    const ssize_t written = ::write(STDOUT_FILENO, text.data(), text.size());
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) {
      error_ = written < 0 ? errno : ENOSPC;  // a write of none: the device took nothing
      return false;
    }
    text.remove_prefix(static_cast<size_t>(written));
  }
  return true;
}

CheckedStandardOutput::CheckedStandardOutput() : previous_(std::cout.rdbuf(&buffer_)) {}

CheckedStandardOutput::~CheckedStandardOutput() {
  std::cout.flush();
  std::cout.rdbuf(previous_);
}

void write_standard_output(std::string_view text) {
  std::cout.write(text.data(), static_cast<std::streamsize>(text.size()));
  flush_standard_output();
}

void flush_standard_output() {
  std::cout.flush();
  const auto* checked = dynamic_cast<const StandardOutputBuffer*>(std::cout.rdbuf());
  int error = checked != nullptr ? checked->error() : 0;
  // What went through stdio (printf) is checked too; its errno is the flush's.
  errno = 0;
  if (error == 0 && (std::fflush(stdout) != 0 || std::ferror(stdout) != 0)) error = errno;
  if (error != 0 || std::cout.bad()) {
    throw InputError(std::string("standard output: ") +
                     (error != 0 ? std::strerror(error) : "a write failed"));
  }
}

}  // namespace walk
