// Text from other languages that LLMs put into RCL programs. The lexer recognises it so that one
// mistake gives one diagnostic, named for what it is, and the parser still sees the RCL that was
// meant (spec section 2):
// - a markdown code fence line (``` or ```rcl): one L006, the fix deletes the line;
// - a line of prose ("Here is the program:") or a markdown list item ("- Start SLAM"): one S015,
//   the fix turns it into a comment; the line gives no tokens;
// - '//' and '/* */' comments and Python docstrings: one L010, read as comments; the fix writes
//   them with '#';
// - '//' as Python's floor division (`n // 2`): one S021, handed on as one flagged '/';
// - prefixed strings (f"...", r'...') and triple-quoted strings used as values: one L011, the
//   string is handed on flagged;
// - 'else if' (and the words elseif, elsif): one S017, handed on as one 'elif' token, so the
//   rest of the chain parses as RCL.
//
// Prose is recognised conservatively, so that no RCL line is ever taken for it: the line has no
// ';', starts with a capitalised word that is no keyword, command, alias or Python keyword,
// followed by another word; and it has at least three words, or two ending in ':' or '.', or it
// is a single capitalised word ending in ':' ("Explanation:"). A markdown list item starts with
// '-', '*', '+' or "1." / "1)" followed by a word, and "**" starts markdown emphasis; no RCL
// statement starts with any of them.

#include "diagnostics/codes.h"
#include "lexer/lexer_internal.h"
#include "lexer/operands.h"

#include <cctype>
#include <string>
#include <string_view>
#include <vector>

namespace rcl::lexer_detail {

namespace {

bool isUpper(char c) {
  return c >= 'A' && c <= 'Z';
}
bool isLetter(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}
bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\f';
}

enum class KeepFirstLine { No, Yes };

/// The lines of a comment written another language's way (`text`, without its delimiters) as
/// '#' lines: the first where the comment starts, the others at `indent`, joined with the
/// text's own line ends (CRLF when it holds a '\r'). Each line loses the spaces around it and,
/// at its start, the characters of `leaders` (the '*' that C comments repeat). Blank lines are
/// dropped, except the first with `keepFirst`, which stays a bare '#' where the comment began;
/// all-blank text is one '#'.
std::string hashComments(std::string_view text, std::string_view indent, std::string_view leaders,
                         KeepFirstLine keepFirst) {
  const bool crlf = text.find('\r') != std::string_view::npos;
  std::string out;
  size_t start = 0;
  bool firstLine = true;
  while (start <= text.size()) {
    size_t stop = text.find('\n', start);
    if (stop == std::string_view::npos) {
      stop = text.size();
    }
    std::string_view part = text.substr(start, stop - start);
    while (!part.empty() &&
           (isSpace(part.front()) || leaders.find(part.front()) != std::string_view::npos)) {
      part.remove_prefix(1);
    }
    while (!part.empty() && (isSpace(part.back()) || part.back() == '\r')) {
      part.remove_suffix(1);
    }
    if (!part.empty() || (firstLine && keepFirst == KeepFirstLine::Yes)) {
      if (!firstLine) {
        out += (crlf ? "\r\n" : "\n") + std::string(indent);
      }
      out += part.empty() ? "#" : "# " + std::string(part);
      firstLine = false;
    }
    start = stop + 1;
  }
  return out.empty() ? "#" : out;
}

std::string lowerCase(std::string_view word) {
  std::string out(word);
  for (char& c : out) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

/// Words that start Python statements and headers; a line starting with one is code the parser
/// explains (`def main():`, `import math`), not prose.
bool isPythonKeyword(std::string_view lower) {
  static constexpr std::string_view kWords[] = {
      "def",    "class", "try",    "except", "finally", "with",   "import", "from",
      "return", "print", "lambda", "assert", "del",     "global", "raise",  "yield",
      "async",  "await", "match",  "case",   "end",     "elseif", "elsif",  "var",
      "let",    "const", "none",   "null",   "main",    "exit",   "quit"};
  for (std::string_view word : kWords) {
    if (word == lower) {
      return true;
    }
  }
  return false;
}

/// A word of prose: letters (with inner apostrophes or hyphens, "Here's", "collision-free"),
/// optionally followed by punctuation. Returns the length of its letters, 0 if it is no word.
size_t proseWordLetters(std::string_view word) {
  size_t i = 0;
  while (i < word.size() && (isLetter(word[i]) || (i > 0 && (word[i] == '\'' || word[i] == '-')) ||
                             static_cast<unsigned char>(word[i]) >= 0x80)) {
    ++i;
  }
  const size_t letters = i;
  while (i < word.size() && (word[i] == ':' || word[i] == ',' || word[i] == '.' || word[i] == '!' ||
                             word[i] == '?' || word[i] == ')')) {
    ++i;
  }
  return i == word.size() ? letters : 0;
}

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) {
      ++i;
    }
    const size_t begin = i;
    while (i < line.size() && !isSpace(line[i])) {
      ++i;
    }
    if (i > begin) {
      words.push_back(line.substr(begin, i - begin));
    }
  }
  return words;
}

} // namespace

uint32_t Lexer::physicalLineEnd(uint32_t from) const {
  uint32_t p = from;
  while (p < size_ && text_[p] != '\n' &&
         !(text_[p] == '\r' && p + 1 < size_ && text_[p + 1] == '\n')) {
    ++p;
  }
  return p;
}

TextRange Lexer::wholeLine(uint32_t at) const {
  uint32_t begin = at;
  while (begin > 0 && text_[begin - 1] != '\n') {
    --begin;
  }
  uint32_t end = physicalLineEnd(at);
  if (end < size_) {
    end += text_[end] == '\r' ? 2 : 1;
  }
  return TextRange{begin, end};
}

bool Lexer::foreignLine() {
  const char c = text_[pos_];
  if (c != '`' && !isUpper(c) && c != '-' && c != '*' && c != '+' && !hasClass(c, kDigit))
      [[likely]] {
    return false;
  }
  const uint32_t end = physicalLineEnd(pos_);
  return c == '`' ? markdownFence(end) : proseLine(end);
}

bool Lexer::markdownFence(uint32_t lineEnd) {
  if (text_.compare(pos_, 3, "```") != 0) {
    return false;
  }
  // ``` or ```rcl, ```python: the backticks and at most one word.
  uint32_t p = pos_;
  while (p < lineEnd && text_[p] == '`') {
    ++p;
  }
  while (p < lineEnd && (hasClass(text_[p], kIdentPart) || text_[p] == '+' || text_[p] == '-')) {
    ++p;
  }
  uint32_t end = p;
  while (p < lineEnd && isSpace(text_[p])) {
    ++p;
  }
  if (p != lineEnd) {
    return false;
  }
  const std::string fence(text_.substr(pos_, end - pos_));
  Diagnostic* d = report(codes::IllegalCharacter, TextRange{pos_, end},
                         "illegal characters '" + shortened(fence) +
                             "': a markdown code fence is not part of an RCL program",
                         "send only the program text: delete the ``` lines around it");
  addFix(d, "Delete the line", wholeLine(pos_), "");
  pos_ = lineEnd;
  return true;
}

bool Lexer::proseLine(uint32_t lineEnd) {
  uint32_t end = lineEnd;
  while (end > pos_ && (isSpace(text_[end - 1]) || text_[end - 1] == '\r')) {
    --end;
  }
  const std::string_view line = text_.substr(pos_, end - pos_);
  if (line.find(';') != std::string_view::npos || line.size() > 2000) {
    return false;
  }
  std::vector<std::string_view> words = splitWords(line);
  if (words.empty()) {
    return false;
  }
  bool listItem = false;
  const std::string_view first = words.front();
  if (first == "-" || first == "*" || first == "+" ||
      (first.size() >= 2 && (first.back() == '.' || first.back() == ')') &&
       first.find_first_not_of("0123456789") == first.size() - 1)) {
    listItem = words.size() >= 2 && proseWordLetters(words[1]) > 0;
  } else if (first.substr(0, 2) == "**") {
    listItem = words.front().size() > 2 && isLetter(words.front()[2]);
  }
  if (!listItem) {
    if (!isUpper(first[0])) {
      return false;
    }
    const size_t letters = proseWordLetters(first);
    if (letters == 0) {
      return false;
    }
    const std::string lower = lowerCase(first.substr(0, letters));
    if (keywords_.find(first.substr(0, letters)) != nullptr || keywords_.find(lower) != nullptr ||
        commands_.alias(lower) != nullptr || isPythonKeyword(lower)) {
      return false;
    }
    const char last = line.back();
    if (words.size() == 1) {
      // "Explanation:", "Sure!", "Done."
      if ((last != ':' && last != '!' && last != '.') || letters + 1 != first.size()) {
        return false;
      }
    } else {
      if (proseWordLetters(words[1]) == 0) {
        return false;
      }
      if (words.size() == 2 && last != ':' && last != '.') {
        return false;
      }
    }
  }
  const TextRange range{pos_, end};
  Diagnostic* d = report(codes::ProseLine, range,
                         listItem ? "this line is a markdown list item, not RCL code"
                                  : "this line is prose, not RCL code",
                         "an RCL program holds only statements and '#' comments: delete the line, "
                         "or start it with '#' to keep it as a comment",
                         Phase::Syntactic);
  addFix(d, "Turn the line into a comment", TextRange{pos_, pos_}, "# ");
  addFix(d, "Delete the line", wholeLine(pos_), "");
  pos_ = lineEnd;
  return true;
}

// --- comments -------------------------------------------------------------------------------

void Lexer::slash() {
  const uint32_t begin = pos_;
  const char next = begin + 1 < size_ ? text_[begin + 1] : '\0';
  if (next != '/' && next != '*') [[likely]] {
    simpleOperator('/');
    return;
  }
  const bool afterValue =
      lineHasToken_ && !out_.tokens.empty() && endsOperand(out_.tokens.back().kind);
  const uint32_t lineEnd = physicalLineEnd(begin);
  if (next == '/') {
    // `n // 2` is Python's floor division: after a value, before one operand that the line goes
    // on after. `x = 1  // start` and `// Start SLAM` are comments.
    bool division = false;
    if (afterValue) {
      uint32_t q = begin + 2;
      while (q < lineEnd && isSpace(text_[q])) {
        ++q;
      }
      if (q < lineEnd && (hasClass(text_[q], kDigit) || text_[q] == '(' || text_[q] == '.')) {
        division = true;
      } else if (q < lineEnd && hasClass(text_[q], kIdentStart) && !isUpper(text_[q])) {
        while (q < lineEnd && hasClass(text_[q], kIdentPart)) {
          ++q;
        }
        while (q < lineEnd && isSpace(text_[q])) {
          ++q;
        }
        division = q == lineEnd ||
                   std::string_view(";)]+-*/%,=<>!#").find(text_[q]) != std::string_view::npos;
      }
    }
    if (division) {
      report(codes::ForeignStatement, TextRange{begin, begin + 2},
             "RCL has no '//' operator: Python's floor division does not exist here",
             "write '/' for the quotient (it may have a fraction), or '%' for the remainder",
             Phase::Syntactic);
      token(TokenKind::Slash, begin, begin + 2, TokenHasError);
      pos_ = begin + 2;
      return;
    }
    uint32_t end = lineEnd;
    while (end > begin && (isSpace(text_[end - 1]) || text_[end - 1] == '\r')) {
      --end;
    }
    Diagnostic* d = report(codes::ForeignComment, TextRange{begin, end},
                           "'//' does not start a comment in RCL", "RCL comments start with '#'");
    addFix(d, "Change '//' to '#'", TextRange{begin, begin + 2}, "#");
    pos_ = begin + 1; // comment() skips from the character after pos_
    comment();
    return;
  }
  // '/*': a C comment, up to '*/' (over several lines) or the end of the file.
  if (afterValue) {
    simpleOperator('/'); // `x /*y`: a '/' and a '*', which the parser explains
    return;
  }
  const size_t close = text_.find("*/", begin + 2);
  const uint32_t end = close == std::string_view::npos ? size_ : static_cast<uint32_t>(close) + 2;
  uint32_t after = end;
  while (after < size_ && isSpace(text_[after])) {
    ++after;
  }
  const bool alone = close != std::string_view::npos &&
                     (after == size_ || text_[after] == '\n' || text_[after] == '\r');
  Diagnostic* d = report(codes::ForeignComment, TextRange{begin, end},
                         close == std::string_view::npos
                             ? "'/*' does not start a comment in RCL, and it is never closed"
                             : "'/* ... */' is not a comment in RCL",
                         "RCL comments start with '#' and run to the end of the line");
  if (alone) {
    // Each line of the comment becomes a '#' line at the indentation of the first.
    const TextRange line = wholeLine(begin);
    addFix(d, "Write it as a '#' comment", TextRange{begin, end},
           hashComments(text_.substr(begin + 2, end - 2 - (begin + 2)),
                        text_.substr(line.begin, begin - line.begin), "*", KeepFirstLine::Yes));
  }
  invalidUtf8In(begin + 2, end);
  pos_ = end;
}

bool Lexer::tripleQuoted() {
  const uint32_t begin = pos_;
  const char quote = text_[begin];
  if (begin + 2 >= size_ || text_[begin + 1] != quote || text_[begin + 2] != quote) {
    return false;
  }
  const std::string closer(3, quote);
  const size_t close = text_.find(closer, begin + 3);
  const uint32_t end = close == std::string_view::npos ? size_ : static_cast<uint32_t>(close) + 3;
  const std::string_view contents =
      text_.substr(begin + 3, (close == std::string_view::npos ? size_ : close) - (begin + 3));
  const bool multiline = contents.find('\n') != std::string_view::npos;
  uint32_t after = end;
  while (after < size_ && isSpace(text_[after])) {
    ++after;
  }
  const bool restOfLineEmpty =
      after == size_ || text_[after] == '\n' || text_[after] == '\r' || text_[after] == '#';
  invalidUtf8In(begin + 3, end);
  if (!lineHasToken_ && restOfLineEmpty) {
    // A docstring: text on lines of its own. It is a comment the Python way.
    Diagnostic* d = report(codes::ForeignComment, TextRange{begin, end},
                           close == std::string_view::npos
                               ? "RCL has no docstrings, and this one is never closed"
                               : "RCL has no docstrings: text in " + closer + " is not a comment",
                           "write comments with '#' at the start of each line");
    if (close != std::string_view::npos) {
      const TextRange line = wholeLine(begin);
      addFix(d, "Write it as a '#' comment", TextRange{begin, end},
             hashComments(contents, text_.substr(line.begin, begin - line.begin), "",
                          KeepFirstLine::No));
    }
    pos_ = end;
    return true;
  }
  // A triple-quoted string used as a value: a string, flagged.
  Diagnostic* d =
      report(codes::StringPrefix, TextRange{begin, end}, "RCL has no triple-quoted strings",
             "write a string with one quote on each side, on one line");
  if (!multiline && close != std::string_view::npos &&
      contents.find(quote) == std::string_view::npos &&
      contents.find('\\') == std::string_view::npos) {
    addFix(d, "Use single quotes", TextRange{begin, end},
           std::string(1, quote) + std::string(contents) + std::string(1, quote));
  }
  pos_ = end;
  token(TokenKind::String, begin, end, TokenHasError);
  return true;
}

// --- prefixed strings -----------------------------------------------------------------------

bool Lexer::prefixedString(uint32_t begin, uint32_t quote) {
  const std::string prefix = lowerCase(text_.substr(begin, quote - begin));
  static constexpr std::string_view kPrefixes[] = {"f", "r", "b", "u", "rb", "br", "fr", "rf"};
  bool known = false;
  for (std::string_view p : kPrefixes) {
    known = known || p == prefix;
  }
  if (!known) {
    return false;
  }
  // The previous token, to offer the split of `say f"..."` into several says.
  const bool afterSay = lineHasToken_ && !out_.tokens.empty() &&
                        out_.tokens.back().kind == TokenKind::Command1 &&
                        commands_.at(out_.tokens.back().command).name == "say";
  const TextRange sayRange = afterSay ? out_.tokens.back().range : TextRange{};
  const size_t first = out_.tokens.size();
  pos_ = quote;
  if (!tripleQuoted()) {
    string();
  }
  Token* lexed = nullptr;
  for (size_t i = first; i < out_.tokens.size(); ++i) {
    if (out_.tokens[i].kind == TokenKind::String) {
      lexed = &out_.tokens[i];
      break;
    }
  }
  if (lexed == nullptr) {
    return true; // a docstring, already reported
  }
  lexed->range.begin = begin;
  lexed->flags |= TokenHasError;
  const TextRange range = lexed->range;
  if (range.end - quote < 2 || text_[range.end - 1] != text_[quote] ||
      (range.end - quote >= 6 && text_.compare(quote, 3, std::string(3, text_[quote])) == 0)) {
    return true; // unterminated or triple-quoted: already reported, one diagnostic per token
  }
  const std::string_view body = text_.substr(quote + 1, range.end - quote - 2);
  const std::string shownPrefix(text_.substr(begin, quote - begin));
  const bool format = prefix.find('f') != std::string::npos;
  const bool braces =
      body.find('{') != std::string_view::npos || body.find('}') != std::string_view::npos;
  const bool backslash = body.find('\\') != std::string_view::npos;
  if (!format || !braces) {
    const bool raw = prefix.find('r') != std::string::npos;
    Diagnostic* d =
        report(codes::StringPrefix, range, "RCL strings have no '" + shownPrefix + "' prefix",
               "remove the '" + shownPrefix + "': RCL has only plain strings");
    if (!(raw && backslash)) {
      addFix(d, "Remove the '" + shownPrefix + "'", TextRange{begin, quote}, "");
    }
    return true;
  }
  // An f-string with values in it. RCL cannot turn values into text; `say` can say them in turn.
  const char q = text_[quote];
  std::vector<std::string> parts;
  bool simple = true;
  for (size_t i = 0; i < body.size() && simple;) {
    const size_t open = body.find_first_of("{}", i);
    const size_t literalEnd = open == std::string_view::npos ? body.size() : open;
    if (literalEnd > i) {
      parts.push_back(std::string(1, q) + std::string(body.substr(i, literalEnd - i)) +
                      std::string(1, q));
    }
    if (open == std::string_view::npos) {
      break;
    }
    const size_t close = body.find('}', open);
    if (body[open] == '}' || close == std::string_view::npos) {
      simple = false;
      break;
    }
    std::string_view expr = body.substr(open + 1, close - open - 1);
    while (!expr.empty() && isSpace(expr.front())) {
      expr.remove_prefix(1);
    }
    while (!expr.empty() && isSpace(expr.back())) {
      expr.remove_suffix(1);
    }
    // Only a name, or a name with a constant index: anything else may not be RCL.
    size_t k = 0;
    while (k < expr.size() && hasClass(expr[k], k == 0 ? kIdentStart : kIdentPart)) {
      ++k;
    }
    if (k == 0 || keywords_.find(expr.substr(0, k)) != nullptr) {
      simple = false;
      break;
    }
    if (k < expr.size()) {
      const std::string_view rest = expr.substr(k);
      simple =
          rest.size() >= 3 && rest.front() == '[' && rest.back() == ']' &&
          rest.substr(1, rest.size() - 2).find_first_not_of("0123456789") == std::string_view::npos;
    }
    parts.emplace_back(expr);
    i = close + 1;
  }
  std::string example;
  for (const std::string& part : parts) {
    example += (example.empty() ? "say " : "; say ") + part;
  }
  Diagnostic* d = report(codes::StringPrefix, range,
                         "RCL has no f-strings: the values in braces are not put into the text",
                         simple && !parts.empty() && !backslash
                             ? "RCL cannot turn values into text; say the parts in turn: '" +
                                   shortened(example) + ";'"
                             : "RCL cannot turn values into text; say the parts in turn, e.g. "
                               "'say \"Found \"; say n;'");
  if (afterSay && simple && !parts.empty() && !backslash) {
    addFix(d, "Say the parts in turn", TextRange{sayRange.begin, range.end}, example);
  }
  return true;
}

// --- else if --------------------------------------------------------------------------------

bool Lexer::elseIf(uint32_t begin, uint32_t end, TokenKind kind) {
  if (kind == TokenKind::If) {
    if (!lineHasToken_ || out_.tokens.empty() || out_.tokens.back().kind != TokenKind::Else ||
        out_.tokens.back().synthetic()) {
      return false;
    }
    Token& elseToken = out_.tokens.back();
    elseToken.kind = TokenKind::Elif;
    elseToken.range.end = end;
    Diagnostic* d = report(codes::ElseIf, elseToken.range, "'else if' is written 'elif' in RCL",
                           "write 'elif' and the condition, e.g. 'elif x > 2:'", Phase::Syntactic);
    addFix(d, "Change to 'elif'", elseToken.range, "elif");
    lastTokenEnd_ = end;
    return true;
  }
  const std::string_view word = text_.substr(begin, end - begin);
  if (word != "elseif" && word != "elsif" && word != "else_if" && word != "elif_") {
    return false;
  }
  uint32_t p = end;
  while (p < size_ && isSpace(text_[p])) {
    ++p;
  }
  if (lineHasToken_ || (p < size_ && text_[p] == '=')) {
    return false; // a variable of that name
  }
  Diagnostic* d = report(codes::ElseIf, TextRange{begin, end},
                         "'" + std::string(word) + "' is written 'elif' in RCL",
                         "write 'elif' and the condition, e.g. 'elif x > 2:'", Phase::Syntactic);
  addFix(d, "Change to 'elif'", TextRange{begin, end}, "elif");
  token(TokenKind::Elif, begin, end);
  return true;
}

} // namespace rcl::lexer_detail
