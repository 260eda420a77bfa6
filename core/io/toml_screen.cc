#include "core/io/toml_screen.h"

#include <cstddef>
#include <cstdio>

#include "core/models/error.h"

using drogue::core::models::InputError;

namespace drogue::core::io {
namespace {

/// Length of the valid UTF-8 sequence at text[i] (2–4), or 0 when it is not one (overlong
/// forms, surrogates and code points above U+10FFFF are invalid).
std::size_t Utf8Length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xbf;  // the allowed range of the second byte
  if (b0 >= 0xc2 && b0 <= 0xdf) {
    n = 2;
  } else if (b0 >= 0xe0 && b0 <= 0xef) {
    n = 3;
    if (b0 == 0xe0) lo = 0xa0;  // overlong
    if (b0 == 0xed) hi = 0x9f;  // surrogates
  } else if (b0 >= 0xf0 && b0 <= 0xf4) {
    n = 4;
    if (b0 == 0xf0) lo = 0x90;  // overlong
    if (b0 == 0xf4) hi = 0x8f;  // above U+10FFFF
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xbf) return 0;
  }
  return n;
}

enum class Where { kBare, kComment, kBasic, kLiteral, kMultiBasic, kMultiLiteral };

bool StartsWith(std::string_view text, std::size_t i, std::string_view s) {
  return text.substr(i, s.size()) == s;
}

/// Whether the backslash at text[i] escapes a printable ASCII character (skipped with it);
/// anything else is left to the screen and to toml++.
bool EscapesAscii(std::string_view text, std::size_t i) {
  if (i + 1 >= text.size()) return false;
  const auto next = static_cast<unsigned char>(text[i + 1]);
  return next >= 0x20 && next < 0x7f;
}

/// Whether text[i] is the first character of its line but blanks.
bool AtLineStart(std::string_view text, std::size_t line_start, std::size_t i) {
  for (std::size_t k = line_start; k < i; ++k) {
    if (text[k] != ' ' && text[k] != '\t') return false;
  }
  return true;
}

/// A bare-key character or a quote: what may follow the "[" of a table header.
bool StartsKey(char ch) {
  return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') ||
         ch == '_' || ch == '-' || ch == '"' || ch == '\'';
}

/// Whether a quote after `before` can open a string: after a blank, '=', '[', ',', '{' or
/// '.' (a value, an array element, an inline-table key, a quoted part of a dotted key).
bool OpensString(char before) {
  return before == ' ' || before == '\t' || before == '=' || before == '[' || before == ',' ||
         before == '{' || before == '.';
}

/// A character of a bare token: a key, a number, a boolean, a date or a time.
bool InBareToken(char ch) {
  return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') ||
         ch == '_' || ch == '-' || ch == '+' || ch == '.' || ch == ':';
}

/// Whether the bare token starting with a digit at text[i] is a date or a time: it has a ':'
/// or a '-' that is no exponent's sign ("1e-5" is a number, "2000-01-01" a date).
bool IsDateOrTime(std::string_view text, std::size_t i) {
  for (std::size_t k = i + 1; k < text.size() && InBareToken(text[k]); ++k) {
    if (text[k] == ':') return true;
    if (text[k] == '-' && text[k - 1] != 'e' && text[k - 1] != 'E') return true;
  }
  return false;
}

}  // namespace

void ScreenTomlText(std::string_view text, const std::string& source) {
  std::size_t line = 1;
  std::size_t line_start = 0;
  const auto fail = [&](std::size_t i, const std::string& what) {
    throw InputError((source.empty() ? "" : source + ": ") + "line " + std::to_string(line) +
                     ", column " + std::to_string(i - line_start + 1) + ": " + what);
  };
  const auto hex = [&](std::size_t i) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(text[i])));
    return std::string(buf);
  };
  Where where = Where::kBare;
  std::size_t array_depth = 0;  // open '[' of array values (not of table headers)
  std::string open;             // the open '[' (arrays) and '{' (inline tables), innermost last
  std::size_t i = 0;
  while (i < text.size()) {
    const char ch = text[i];
    const auto byte = static_cast<unsigned char>(ch);
    if (ch == '\n') {
      // A newline ends a comment; in a one-line string it is an error toml++ reports.
      if (where == Where::kComment || where == Where::kBasic || where == Where::kLiteral) {
        where = Where::kBare;
      }
      ++i;
      ++line;
      line_start = i;
      continue;
    }
    if ((byte < 0x20 && ch != '\t' && ch != '\r') || byte == 0x7f) {
      fail(i, "control byte " + hex(i) + " (TOML text may hold only tab, LF and CR)");
    }
    if (byte >= 0x80) {
      const std::size_t n = Utf8Length(text, i);
      if (n == 0) fail(i, "byte " + hex(i) + " is not valid UTF-8");
      // Only in comments: toml++ 3.3.0 reaches TOML_UNREACHABLE on a non-ASCII character in
      // a token it scans as bare, and the fuzzers keep finding texts the screen reads as a
      // string where toml++ scans on bare ("-0.\"49Ǿ…", "[\"\"\"\"…"). A comment is
      // safe whichever way a quote before it is read: toml++ then is in a comment or a
      // string. Every value a case holds is ASCII (titles, names, paths, numbers).
      if (where != Where::kComment) {
        fail(i, "a non-ASCII character outside a comment (case files are ASCII except in "
                "comments)");
      }
      i += n;
      continue;
    }
    switch (where) {
      case Where::kBare:
        if (ch >= '0' && ch <= '9' && (i == line_start || !InBareToken(text[i - 1])) &&
            IsDateOrTime(text, i)) {
          // toml++ 3.3.0 asserts in parse_value() on a date followed by a blank and one digit
          // ("2000-01-01 0", a sequence-case fuzzer finding). A case holds no date or time,
          // so none reaches its date-time parser.
          fail(i, "a date or time (a case holds numbers, strings, booleans, arrays and tables)");
        }
        if (ch == ']' && array_depth > 0) {
          --array_depth;
          if (!open.empty() && open.back() == '[') open.pop_back();
        }
        if (ch == '[' && (array_depth > 0 || !AtLineStart(text, line_start, i))) {
          ++array_depth;  // an array value (its rows may start a line: "  [0.5, 1],")
          open.push_back('[');
        } else if (ch == '[') {
          // toml++ 3.3.0 asserts in parse_key() when a table header's first character is
          // neither a bare-key character nor a quote ("[+", "[\0"); a line starting with
          // "[" must go on with one (an array row such as "[+1, 2]" is refused with it).
          std::size_t k = i + 1;
          if (k < text.size() && text[k] == '[') ++k;
          while (k < text.size() && (text[k] == ' ' || text[k] == '\t')) ++k;
          if (k >= text.size() || !StartsKey(text[k])) {
            fail(k, "a line starting with '[' must go on with a key (letters, digits, '_', '-') "
                    "or a quoted key");
          }
        }
        if (ch == '{') open.push_back('{');
        if (ch == '}') {
          // toml++ 3.3.0 asserts in parse_value() on a '}' where an array expects a value
          // ("[1, }2]", a fuzzer finding); outside strings and comments a '}' only closes
          // an inline table, so one that closes none is refused, and nothing valid is.
          // Likewise in an array inside an inline table ("{ a = [1, }", a sequence-case
          // fuzzer finding): the '}' must close the innermost open bracket.
          if (open.empty() || open.back() != '{') fail(i, "a '}' that closes no inline table");
          open.pop_back();
        }
        if ((ch == '"' || ch == '\'') && i > line_start && !OpensString(text[i - 1])) {
          // A quote glued to a bare value ("19\"…") does not open a string for toml++: it
          // scans on as one bare token, and a non-ASCII character there reaches its
          // TOML_UNREACHABLE (a sweep-spec fuzzer finding). TOML allows it nowhere.
          fail(i, "a quote right after a bare value (a string starts after '=', '[', ',', "
                  "'{', '.' or a blank)");
        }
        if (ch == '#') {
          where = Where::kComment;
        } else if (StartsWith(text, i, "\"\"\"")) {
          where = Where::kMultiBasic;
          i += 3;
          continue;
        } else if (StartsWith(text, i, "'''")) {
          where = Where::kMultiLiteral;
          i += 3;
          continue;
        } else if (ch == '"') {
          where = Where::kBasic;
        } else if (ch == '\'') {
          where = Where::kLiteral;
        }
        break;
      case Where::kComment:
        break;
      case Where::kBasic:
        if (ch == '\\') {
          if (EscapesAscii(text, i)) ++i;  // skip the escaped character
        } else if (ch == '"') {
          where = Where::kBare;
        }
        break;
      case Where::kLiteral:
        if (ch == '\'') where = Where::kBare;
        break;
      case Where::kMultiBasic:
      case Where::kMultiLiteral: {
        const char quote = where == Where::kMultiBasic ? '"' : '\'';
        if (where == Where::kMultiBasic && ch == '\\') {
          if (EscapesAscii(text, i)) ++i;
          break;
        }
        if (ch == quote) {
          // Three to five quotes close the string (up to two belong to it).
          std::size_t run = 0;
          while (i + run < text.size() && text[i + run] == quote && run < 5) ++run;
          if (run >= 3) {
            where = Where::kBare;
            i += run;
            continue;
          }
          i += run;
          continue;
        }
        break;
      }
    }
    ++i;
  }
}

}  // namespace drogue::core::io
