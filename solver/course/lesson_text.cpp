#include "solver/course/lesson_text.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "solver/base/input_error.h"
#include "solver/base/utf8.h"

namespace walk {

namespace {

std::string file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a named pipe";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Closes the descriptor on every path out.
struct FileDescriptor {
  int fd;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

// Where the scanner is: TOML's four kinds of string, a comment, or plain TOML.
enum class Context { Plain, Comment, Basic, Literal, MultiBasic, MultiLiteral };

// The closing delimiter of a multi-line string at text[i] with the one or two quotes TOML
// allows inside it just before (`"""a""""` ends with `a"`): its length, or 0.
size_t multiline_end(std::string_view text, size_t i, char quote) {
  size_t run = 0;
  while (i + run < text.size() && text[i + run] == quote && run < 5) ++run;
  return run >= 3 ? run : 0;
}

// How many bytes of ASCII at text[i] the scanner takes as one token, and where it is after.
size_t scan_ascii(std::string_view text, size_t i, Context& context) {
  const char c = text[i];
  const auto at = [&](std::string_view s) { return text.substr(i, s.size()) == s; };
  switch (context) {
    case Context::Plain:
      if (c == '#') context = Context::Comment;
      if (at(R"(""")")) {
        context = Context::MultiBasic;
        return 3;
      }
      if (at("'''")) {
        context = Context::MultiLiteral;
        return 3;
      }
      if (c == '"') context = Context::Basic;
      if (c == '\'') context = Context::Literal;
      return 1;
    case Context::Comment:
      if (c == '\n') context = Context::Plain;
      return 1;
    case Context::Basic:
    case Context::MultiBasic:
      // An escaped quote or backslash does not end the string.
      if (c == '\\' && i + 1 < text.size() && text[i + 1] != '\n' &&
          static_cast<unsigned char>(text[i + 1]) < 0x80) {
        return 2;
      }
      if (context == Context::Basic && (c == '"' || c == '\n')) {
        context = Context::Plain;  // a newline ends it too: the parser reports that
        return 1;
      }
      if (context == Context::MultiBasic) {
        if (const size_t end = multiline_end(text, i, '"')) {
          context = Context::Plain;
          return end;
        }
      }
      return 1;
    case Context::Literal:
      if (c == '\'' || c == '\n') context = Context::Plain;
      return 1;
    case Context::MultiLiteral:
      if (const size_t end = multiline_end(text, i, '\'')) {
        context = Context::Plain;
        return end;
      }
      return 1;
  }
  return 1;
}

// Whether text[i] is a line-ending backslash of a multi-line basic string (only blanks
// follow it on its line): the string then skips the whitespace that follows.
bool is_line_ending_backslash(std::string_view text, size_t i) {
  if (text[i] != '\\') return false;
  size_t k = i + 1;
  while (k < text.size() && (text[k] == ' ' || text[k] == '\t' || text[k] == '\r')) ++k;
  return k < text.size() && text[k] == '\n';
}

}  // namespace

std::string read_lesson_text(const std::string& path) {
  const std::string shown = "--lesson " + quoted_text(path, kMaxPathShown);
  if (path.empty()) throw InputError("--lesson needs a file name (it was given as '')");
  // O_NONBLOCK: a FIFO swapped in after any check still does not block the open; the
  // fstat of what was opened decides.
  const FileDescriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (file.fd < 0) {
    throw InputError(shown + ": cannot open the file for reading (" + std::strerror(errno) + ")");
  }
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) {
    throw InputError(shown + ": cannot read the file (" + std::strerror(errno) + ")");
  }
  if (!S_ISREG(info.st_mode)) {
    throw InputError(shown + " is " + file_kind(info.st_mode) + ", not a lesson file");
  }
  if (static_cast<unsigned long long>(info.st_size) > kMaxLessonBytes) {
    throw InputError(shown + " is " + std::to_string(info.st_size) + " bytes, more than the " +
                     std::to_string(kMaxLessonBytes) + " a lesson may have");
  }
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = ::read(file.fd, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw InputError(shown + ": cannot read the file (" + std::strerror(errno) + ")");
    if (got == 0) break;
    // The file may grow after the fstat.
    if (text.size() + static_cast<size_t>(got) > kMaxLessonBytes) {
      throw InputError(shown + " is more than the " + std::to_string(kMaxLessonBytes) +
                       " bytes a lesson may have");
    }
    text.append(buffer, static_cast<size_t>(got));
  }
  return text;
}

void check_lesson_text(const std::string& path, std::string_view text) {
  size_t line = 1, column = 1;
  auto refuse = [&](const std::string& what) {
    throw InputError(escaped_text(path, kMaxPathShown) + ":" + std::to_string(line) + ":" +
                     std::to_string(column) + ": " + what);
  };
  Context context = Context::Plain;
  bool skipping_blanks = false;                            // after a line-ending backslash
  size_t i = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;  // a byte-order mark
  while (i < text.size()) {
    if (static_cast<unsigned char>(text[i]) >= 0x80) {
      const size_t begin = i;
      const char32_t code_point = next_code_point(text, i);
      const std::string_view character = text.substr(begin, i - begin);
      if (code_point == kReplacementCharacter && character != "\uFFFD") {
        refuse("the file is not UTF-8 text (byte " + escaped_text(character) + ")");
      }
      if (skipping_blanks) {
        // toml++ 3.3 reaches TOML_UNREACHABLE here too (its issue #190).
        refuse(quoted_text(character) +
               " right after a line-ending backslash in a multi-line string; start the line "
               "with an ASCII character");
      }
      if (context == Context::Plain) {
        refuse(quoted_text(character) +
               " outside a string or a comment; TOML allows only ASCII there (write 40, not "
               "40°; a unit goes in a comment)");
      }
      ++column;
      continue;
    }
    const char c = text[i];
    if (context == Context::MultiBasic && is_line_ending_backslash(text, i)) {
      skipping_blanks = true;
    } else if (c != ' ' && c != '\t' && c != '\r' && c != '\n') {
      skipping_blanks = false;
    }
    const size_t length = scan_ascii(text, i, context);
    for (size_t k = 0; k < length && i < text.size(); ++k, ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
  }
}

}  // namespace walk
