// What the lexer says about a character that is not RCL (L006).
//
// Illegal characters are dropped with one L006 each, except that a run of the same character
// is one bad token and gets one diagnostic ("&&", "$$", a block of NUL bytes); the fix of "&&",
// "||" and '!' writes 'and', 'or' and 'not' (the parser keeps it only if the statement then
// parses: parser.cpp). Where the illegal characters quote a text, the lexer hands on what was
// meant, flagged, so the parser sees the statement that was meant:
// - a curly-quoted string “...” or ‘...’, or a `backticked` one, closed on the same line, is a
//   STRING with one L006 at the whole string and a fix to straight quotes; a lone curly quote
//   or backtick is just dropped;
// - a '.' between names is a method call or attribute (`objs.append(x)`, `math.pi`): one L006
//   that says RCL has none; `robot.forward(1)` and `time.sleep(2)` name a command (or what
//   LLMs call it) after the '.', so the receiver is dropped with the '.' and the fix deletes
//   both; otherwise the '.' and the name after it are dropped.
// Non-ASCII characters (letters, no-break spaces, dashes, ≤) are illegal outside strings and
// comments; the hint names the ASCII replacement where there is an obvious one.

#include "diagnostics/codes.h"
#include "lexer/lexer_internal.h"

#include <cctype>
#include <cstdint>
#include <string>
#include <string_view>

namespace rcl::lexer_detail {

namespace {

/// What to tell about a non-ASCII character that LLMs and word processors put into code.
struct CharAdvice {
  uint32_t codePoint;
  const char* name;        // for invisible characters, shown instead of the character itself
  const char* replacement; // the ASCII text that was meant, or "" to delete
  const char* hint;
};

constexpr CharAdvice kCharAdvice[] = {
    {0x00A0, "no-break space", " ", "a no-break space: use a normal space"},
    {0x2002, "en space", " ", "a non-ASCII space: use a normal space"},
    {0x2003, "em space", " ", "a non-ASCII space: use a normal space"},
    {0x2009, "thin space", " ", "a non-ASCII space: use a normal space"},
    {0x202F, "narrow no-break space", " ", "a non-ASCII space: use a normal space"},
    {0x3000, "ideographic space", " ", "a non-ASCII space: use a normal space"},
    {0x200B, "zero-width space", "", "an invisible character: remove it"},
    {0x200C, "zero-width non-joiner", "", "an invisible character: remove it"},
    {0x200D, "zero-width joiner", "", "an invisible character: remove it"},
    {0x2060, "word joiner", "", "an invisible character: remove it"},
    {0xFEFF, "byte order mark", "", "an invisible byte order mark: remove it"},
    {0x00B0, nullptr, "", "angles are plain numbers in degrees: remove the '°'"},
    {0x2010, nullptr, "-", "use '-' for minus"},
    {0x2011, nullptr, "-", "use '-' for minus"},
    {0x2012, nullptr, "-", "use '-' for minus"},
    {0x2013, nullptr, "-", "use '-' for minus"},
    {0x2014, nullptr, "-", "use '-' for minus"},
    {0x2212, nullptr, "-", "use '-' for minus"},
    {0x00D7, nullptr, "*", "use '*' for multiplication"},
    {0x22C5, nullptr, "*", "use '*' for multiplication"},
    {0x00F7, nullptr, "/", "use '/' for division"},
    {0x2264, nullptr, "<=", "use '<=' for less than or equal"},
    {0x2265, nullptr, ">=", "use '>=' for greater than or equal"},
    {0x2260, nullptr, "!=", "use '!=' for not equal"},
    {0xFF08, nullptr, "(", "a full-width '(': use the ASCII one"},
    {0xFF09, nullptr, ")", "a full-width ')': use the ASCII one"},
    {0xFF0C, nullptr, ",", "a full-width ',': use the ASCII one"},
    {0xFF1A, nullptr, ":", "a full-width ':': use the ASCII one"},
    {0xFF1B, nullptr, ";", "a full-width ';': use the ASCII one"},
    {0xFF1D, nullptr, "=", "a full-width '=': use the ASCII one"},
    {0x2018, nullptr, "'", "use straight quotes \" or '"},
    {0x2019, nullptr, "'", "use straight quotes \" or '"},
    {0x201C, nullptr, "\"", "use straight quotes \" or '"},
    {0x201D, nullptr, "\"", "use straight quotes \" or '"},
    {0x201E, nullptr, "\"", "use straight quotes \" or '"},
};

/// What deleting the characters at `range` removes: at the start of a line's code (`$ y = 1;`)
/// also the blanks after them, so the line keeps its indentation and gains none (a fix-it
/// must fix: ` y = 1;` would be an unexpected indent).
TextRange deletion(std::string_view text, TextRange range) {
  uint32_t before = range.begin;
  while (before > 0 && (text[before - 1] == ' ' || text[before - 1] == '\t')) {
    --before;
  }
  if (before != 0 && text[before - 1] != '\n' && text[before - 1] != '\r') {
    return range;
  }
  uint32_t end = range.end;
  while (end < text.size() && (text[end] == ' ' || text[end] == '\t')) {
    ++end;
  }
  return {range.begin, end};
}

const CharAdvice* adviceFor(uint32_t codePoint) {
  for (const CharAdvice& advice : kCharAdvice) {
    if (advice.codePoint == codePoint) {
      return &advice;
    }
  }
  return nullptr;
}

/// 0 for no curly quote, else '"' or '\'' for the family of the quote at `codePoint`.
char curlyQuoteFamily(uint32_t codePoint) {
  switch (codePoint) {
  case 0x2018:
  case 0x2019:
    return '\'';
  case 0x201C:
  case 0x201D:
  case 0x201E:
    return '"';
  default:
    return 0;
  }
}

/// True when the '{' at `brace` ends the header of a block, as in `if x > 0 {` or `else {`:
/// only blanks or a comment follow it on its line, and the line starts with a header keyword.
/// Then ':' is the mechanical fix (the block's indentation already says where it ends).
bool bracesAHeader(std::string_view text, uint32_t brace) {
  uint32_t after = brace + 1;
  while (after < text.size() && (text[after] == ' ' || text[after] == '\t')) {
    ++after;
  }
  if (after < text.size() && text[after] != '\n' && text[after] != '\r' && text[after] != '#') {
    return false;
  }
  uint32_t start = brace;
  while (start > 0 && text[start - 1] != '\n' && text[start - 1] != '\r') {
    --start;
  }
  while (start < brace && (text[start] == ' ' || text[start] == '\t')) {
    ++start;
  }
  uint32_t wordEnd = start;
  while (wordEnd < brace && text[wordEnd] >= 'a' && text[wordEnd] <= 'z') {
    ++wordEnd;
  }
  const std::string_view word = text.substr(start, wordEnd - start);
  const bool keyword =
      word == "if" || word == "elif" || word == "else" || word == "while" || word == "for";
  return keyword && (wordEnd == brace || text[wordEnd] == ' ' || text[wordEnd] == '\t');
}

} // namespace

bool Lexer::curlyQuotedString(uint32_t begin, uint32_t length, char family) {
  // Look for the closing quote on the same line: a curly quote of the family or a straight one.
  uint32_t p = begin + length;
  uint32_t closeEnd = 0;
  while (p < size_ && !isLineEndAt(p)) {
    const unsigned char c = byteAt(p);
    if (c == static_cast<unsigned char>(family)) {
      closeEnd = p + 1;
      break;
    }
    if (c < 0x80) {
      ++p;
      continue;
    }
    const Utf8Char next = decodeUtf8(text_, p);
    if (next.length == 0) {
      ++p;
      continue;
    }
    if (next.length == 3 && curlyQuoteFamily(next.codePoint) == family) {
      closeEnd = p + 3;
      break;
    }
    p += next.length;
  }
  if (closeEnd == 0) {
    return false;
  }
  const uint32_t closeLength = byteAt(closeEnd - 1) < 0x80 ? 1 : 3;
  const std::string_view contents =
      text_.substr(begin + length, closeEnd - closeLength - (begin + length));
  const TextRange range{begin, closeEnd};
  Diagnostic* d = report(codes::IllegalCharacter, range,
                         "illegal character '" + std::string(text_.substr(begin, length)) +
                             "': curly quotes do not make a string",
                         "use straight quotes \" or '");
  addFix(d, "Use straight quotes", range,
         std::string(1, family) + std::string(contents) + std::string(1, family));
  invalidUtf8In(begin + length, closeEnd - closeLength);
  pos_ = closeEnd;
  token(TokenKind::String, begin, closeEnd, TokenHasError);
  return true;
}

bool Lexer::backtickString(uint32_t begin) {
  uint32_t p = begin + 1;
  while (p < size_ && byteAt(p) != '`' && !isLineEndAt(p) && text_[p] != '\r') {
    ++p;
  }
  if (p >= size_ || byteAt(p) != '`' || p == begin + 1) {
    return false;
  }
  const std::string_view contents = text_.substr(begin + 1, p - begin - 1);
  const uint32_t end = p + 1;
  const TextRange range{begin, end};
  Diagnostic* d = report(codes::IllegalCharacter, range,
                         "illegal character '`': backticks do not make a string",
                         "use straight quotes \" or '");
  const bool hasDouble = contents.find('"') != std::string_view::npos;
  const bool hasSingle = contents.find('\'') != std::string_view::npos;
  if ((!hasDouble || !hasSingle) && contents.find('\\') == std::string_view::npos) {
    const char quote = hasDouble ? '\'' : '"';
    addFix(d, "Use straight quotes", range,
           std::string(1, quote) + std::string(contents) + std::string(1, quote));
  }
  invalidUtf8In(begin + 1, p);
  pos_ = end;
  token(TokenKind::String, begin, end, TokenHasError);
  return true;
}

bool Lexer::methodCall(uint32_t dot) {
  if (dot == 0 || lastTokenEnd_ != dot || out_.tokens.empty() || dot + 1 >= size_ ||
      !hasClass(text_[dot + 1], kIdentStart)) {
    return false;
  }
  const Token receiverToken = out_.tokens.back();
  if (receiverToken.range.end != dot ||
      !(receiverToken.kind == TokenKind::Identifier || receiverToken.kind == TokenKind::RParen ||
        receiverToken.kind == TokenKind::RBracket || receiverToken.kind == TokenKind::String ||
        isCommandKind(receiverToken.kind))) {
    return false;
  }
  uint32_t nameEnd = dot + 1;
  while (nameEnd < size_ && hasClass(text_[nameEnd], kIdentPart)) {
    ++nameEnd;
  }
  const std::string_view name = text_.substr(dot + 1, nameEnd - dot - 1);
  const std::string receiver(
      text_.substr(receiverToken.range.begin, dot - receiverToken.range.begin));
  std::string lower(name);
  for (char& ch : lower) {
    ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  const CommandInfo* command = commands_.alias(lower);
  if (command != nullptr && !command->isQuery && receiverToken.kind == TokenKind::Identifier) {
    // robot.forward(1), time.sleep(2): the command, on an object RCL does not have.
    out_.tokens.pop_back();
    const TextRange range{receiverToken.range.begin, dot + 1};
    Diagnostic* d =
        report(codes::IllegalCharacter, range,
               "illegal character '.': RCL commands belong to no object, '" + shortened(receiver) +
                   "." + shortened(name) + "' is the command '" + command->name + "'",
               "remove '" + shortened(receiver) + ".' and write the command on its own, e.g. '" +
                   (command->example.empty() ? command->name + ";" : command->example) + "'");
    addFix(d, "Remove '" + shortened(receiver) + ".'", range, "");
    lastTokenEnd_ = receiverToken.range.begin;
    pos_ = dot + 1;
    return true;
  }
  static constexpr std::string_view kModules[] = {"math",  "random", "time",  "os",   "sys",
                                                  "robot", "np",     "numpy", "rospy"};
  bool module = false;
  for (std::string_view m : kModules) {
    module = module || m == receiver;
  }
  std::string hint;
  if (module) {
    hint = "RCL has no modules: use the commands, perception calls and operators RCL has";
  } else if (lower == "append" || lower == "extend" || lower == "insert" || lower == "pop" ||
             lower == "remove" || lower == "sort" || lower == "reverse" || lower == "clear") {
    hint = "RCL lists cannot change: write the whole list at once, e.g. "
           "'names = [\"cup\", \"plate\"];'";
  } else if (lower == "lower" || lower == "upper" || lower == "strip" || lower == "split" ||
             lower == "startswith" || lower == "endswith" || lower == "format" ||
             lower == "replace" || lower == "join" || lower == "find") {
    hint = "RCL has no string methods: compare strings with '==' and 'in', join them with '+'";
  } else if (lower == "keys" || lower == "values" || lower == "items" || lower == "get") {
    hint = "RCL has no dictionaries: use a list, and 'in' to test membership";
  } else if (lower == "x" || lower == "y" || lower == "z") {
    hint = "a position is a tuple: index it, e.g. 'p[0]' for x, 'p[1]' for y, 'p[2]' for z";
  } else {
    hint = "RCL has no methods or attributes: use the commands, perception calls and operators "
           "RCL has";
  }
  const std::string shown = receiverToken.kind == TokenKind::Identifier
                                ? shortened(receiver) + "." + shortened(name)
                                : "." + shortened(name);
  report(codes::IllegalCharacter, TextRange{dot, nameEnd},
         "illegal character '.': RCL has no " +
             std::string(module ? "modules" : "methods or attributes") + " ('" + shown + "')",
         std::move(hint));
  pos_ = nameEnd;
  return true;
}

void Lexer::illegal() {
  const uint32_t begin = pos_;
  const unsigned char c = byteAt(begin);
  if (c >= 0x80) {
    const auto [codePoint, length] = decodeUtf8(text_, begin);
    if (length == 0) {
      pos_ = invalidUtf8(begin);
      return;
    }
    if (const char family = curlyQuoteFamily(codePoint);
        family != 0 && curlyQuotedString(begin, length, family)) {
      return;
    }
    uint32_t end = begin + length;
    while (end + length <= size_ && text_.compare(end, length, text_.substr(begin, length)) == 0) {
      end += length;
    }
    const uint32_t count = (end - begin) / length;
    const CharAdvice* advice = adviceFor(codePoint);
    std::string shown = advice != nullptr && advice->name != nullptr
                            ? codePointName(codePoint) + " (" + advice->name + ")"
                            : "'" + std::string(text_.substr(begin, length)) + "' (" +
                                  codePointName(codePoint) + ")";
    if (count > 1) {
      shown += ", " + std::to_string(count) + " in a row";
    }
    const TextRange range{begin, end};
    std::string hint = advice != nullptr
                           ? advice->hint
                           : "names and keywords use only ASCII letters, digits and '_'; other "
                             "text belongs in strings or comments";
    Diagnostic* d =
        report(codes::IllegalCharacter, range, "illegal character " + shown, std::move(hint));
    if (advice != nullptr && advice->replacement[0] != '\0') {
      std::string replacement;
      for (uint32_t i = 0; i < count; ++i) {
        replacement += advice->replacement;
      }
      addFix(d, std::string("Replace with '") + advice->replacement + "'", range,
             std::move(replacement));
    } else {
      addFix(d, "Remove it", deletion(text_, range), "");
    }
    pos_ = end;
    return;
  }

  if (c == '`' && backtickString(begin)) {
    return;
  }
  if (c == '.' && methodCall(begin)) {
    return;
  }
  // ASCII. A run of the same character is one bad token ("&&", "$$"), but "!!=" is '!' + "!=".
  uint32_t end = begin + 1;
  while (end < size_ && byteAt(end) == c &&
         !(c == '!' && end + 1 < size_ && text_[end + 1] == '=')) {
    ++end;
  }
  const uint32_t count = end - begin;
  const TextRange range{begin, end};
  const bool control = c < 0x20 || c == 0x7F;
  std::string message = "illegal character ";
  if (control) {
    message += codePointName(c);
    if (count > 1) {
      message += ", " + std::to_string(count) + " in a row";
    }
  } else if (count == 1) {
    message += "'" + std::string(1, static_cast<char>(c)) + "'";
  } else if (count <= 8) {
    message = "illegal characters '" + std::string(text_.substr(begin, count)) + "'";
  } else {
    message +=
        "'" + std::string(1, static_cast<char>(c)) + "', " + std::to_string(count) + " in a row";
  }
  std::string hint;
  std::string replacement;
  bool replace = false;
  switch (c) {
  case '$':
    hint = "names are letters, digits and '_': remove the '$'";
    break;
  case '{':
  case '}':
    hint = "RCL marks blocks by indentation, not braces: end the header with ':' and indent the "
           "block";
    replace = c == '{' && count == 1 && bracesAHeader(text_, begin);
    replacement = ":";
    break;
  case '!':
    hint = "use 'not' to negate, or '!=' for not equal";
    replace = count == 1;
    replacement = end < size_ && text_[end] != ' ' ? "not " : "not";
    break;
  case '&':
    hint = "use 'and'";
    replace = count <= 2;
    replacement = "and";
    break;
  case '|':
    hint = "use 'or'";
    replace = count <= 2;
    replacement = "or";
    break;
  case '`':
    hint = "use straight quotes \" or ' for strings";
    break;
  case '\\':
    hint = "a backslash belongs inside strings; lines inside ( ) or [ ] join without one";
    break;
  case '.':
    hint = "RCL has no '.' operator: names cannot contain '.', and a number needs a digit "
           "before or after its '.'";
    break;
  case '?':
    hint = "RCL has no '?' operator: use if/else";
    break;
  case '^':
    hint = "RCL has no '^' operator: for a power, multiply";
    break;
  case '\0':
    hint = "remove it: NUL bytes cannot appear in program text";
    break;
  default:
    hint = control ? "remove it: control characters cannot appear in program text"
                   : "RCL has no '" + std::string(1, static_cast<char>(c)) + "': remove it";
    break;
  }
  Diagnostic* d = report(codes::IllegalCharacter, range, std::move(message), std::move(hint));
  if (replace) {
    const std::string title = "Replace with '" + replacement + "'"; // before the move below
    TextRange replaced = range;
    // `if x > 0 {` becomes `if x > 0:`, without the blank the brace stood after.
    while (c == '{' && replaced.begin > 0 &&
           (text_[replaced.begin - 1] == ' ' || text_[replaced.begin - 1] == '\t')) {
      --replaced.begin;
    }
    addFix(d, title, replaced, std::move(replacement));
  } else {
    addFix(d, count == 1 ? "Remove it" : "Remove them", deletion(text_, range), "");
  }
  pos_ = end;
}

} // namespace rcl::lexer_detail
