// The RCL lexer: one forward pass over the bytes, no recursion, no backtracking.
//
// Hand-written, decided by measurement (tests/bench/lexer, ~10 MB of generated RCL, CPU time):
// this lexer 420-440 MB/s with layout, brackets, UTF-8 checks and recovery; a re2c scanner of
// the bare token classes 630-670 MB/s. Both beat 300 MB/s; recovery is far simpler by hand.
//
// Decisions where the spec (section 2) leaves room; tests/unit/lexer pins each of them.
// - Layout. A UTF-8 BOM at offset 0 is skipped. Lines end with LF or CRLF; a lone CR is an
//   illegal character. Whitespace is space, tab and form feed. NEWLINE covers the line end
//   ("\n" or "\r\n") of a logical line that holds a token; blank and comment-only lines give
//   nothing; inside ( ) or [ ] line ends are joined. At end of file: a synthetic NEWLINE (empty,
//   at the end) if the last logical line had no line end, synthetic DEDENTs to column 0, EOF.
// - Indentation follows CPython's tokenizer. A tab advances to the next multiple of 8; form feed
//   resets the column. Each level also remembers its column with tabs counted as 1 ("alt"), and
//   a line whose alt column does not order the same way as its real column (equal when equal,
//   greater when greater) is L009, once: the level then adopts the line's alt column, so the
//   following lines indented the same way are not reported again. INDENT covers the leading
//   whitespace; DEDENTs are empty at the first token. The indentation of a line is its leading
//   whitespace, and it is applied when the line's first token is handed on, so a line holding
//   only dropped characters changes nothing.
// - An unindent that matches no outer level is L008 (once): the lexer dedents to the nearest
//   enclosing level (the greatest level below the line's column) and that level remembers the
//   odd column as an alias, so the rest of the block written at that column is not reported
//   again and a line back at the level itself is fine too. An unexpected indent is the parser's.
// - Numbers. A number is scanned as a "number word": the valid prefix, an exponent
//   `[eE][+-]?[0-9]+` right after it, then any [0-9A-Za-z_.]. Two or more '.' make L002; a unit
//   suffix (m cm mm deg rad s ms, or '%' before ; , ) ] : or the line end) L003 with the plain
//   number in metres/degrees/seconds; an exponent, 0x/0b/0o, only-hex letters (12ab) or '_'
//   digit separators (1_000) L003; letters after a '.' (1.5x) L003; any other digit run with a
//   letter or '_' tail (1var, 2nd_cup) is L001 and handed on as an identifier.
// - Strings end at the end of their line. An unterminated one (L004) is followed by synthetic
//   closers for *every* open bracket, without a diagnostic (the string probably swallowed
//   them; the spec's minimum is those opened on its line), then a synthetic ';'. A backslash
//   before the line end is part of the unterminated string, not an escape. Invalid UTF-8 inside
//   a string is L007 and the string is kept (flagged).
// - Illegal characters are dropped with one L006 each, except that a run of the same character
//   is one bad token and gets one diagnostic ("&&", "$$", a block of NUL bytes). A curly-quoted
//   string “...” or ‘...’ closed on the same line is handed on as a flagged STRING with one L006
//   at the whole string and a fix to straight quotes; a lone curly quote is just dropped.
//   Non-ASCII characters (letters, no-break spaces, dashes, ≤) are illegal outside strings and
//   comments; the hint names the ASCII replacement where there is an obvious one.
// - Invalid UTF-8: one L007 per maximal run of bytes that start no valid sequence (overlong
//   forms, surrogates, values past U+10FFFF, stray continuation bytes, truncated sequences),
//   also inside strings and comments; outside them the bytes are dropped.
// - Brackets. An unmatched closer is S009 and dropped. A wrong closer is S010 and handed on as
//   the right one, unless it matches the bracket below the innermost one ("[(1, 2]"): then the
//   innermost was never closed (S008) and the closer closes the outer one. Inside brackets a ';'
//   or ':', a continuation line starting a statement (if elif else while for break continue
//   pass, a Command0/1/3 keyword, or `name =`), or the end of file means the open brackets were
//   never closed: one S008 at each opening bracket, synthetic closers right after the last
//   real token (TokenSynthetic | TokenHasError), and, at a continuation line, the NEWLINE the
//   joining swallowed.
// - At most kMaxLexDiagnostics diagnostics, then one S099 info at the end of the file counting
//   the rest; scanning and flagging go on, so a hostile file costs bounded memory.

#include "lexer/lexer.h"

#include "diagnostics/codes.h"
#include "lexer/literals.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace rcl {

namespace {

// --- character classes ----------------------------------------------------------------------

enum CharClass : uint8_t {
  kIdentStart = 1 << 0, // [A-Za-z_]
  kIdentPart = 1 << 1,  // [A-Za-z0-9_]
  kDigit = 1 << 2,      // [0-9]
  kNumberWord = 1 << 3, // [A-Za-z0-9_.]: what a malformed number may run on with
  kHexLetter = 1 << 4,  // [a-fA-F0-9]
};

constexpr std::array<uint8_t, 256> makeCharClasses() {
  std::array<uint8_t, 256> table{};
  for (int c = 0; c < 256; ++c) {
    uint8_t bits = 0;
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
    const bool digit = c >= '0' && c <= '9';
    if (letter || c == '_') {
      bits |= kIdentStart | kIdentPart | kNumberWord;
    }
    if (digit) {
      bits |= kDigit | kIdentPart | kNumberWord | kHexLetter;
    }
    if (c == '.') {
      bits |= kNumberWord;
    }
    if ((c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F')) {
      bits |= kHexLetter;
    }
    table[static_cast<size_t>(c)] = bits;
  }
  return table;
}

constexpr std::array<uint8_t, 256> kCharClass = makeCharClasses();

inline bool hasClass(char c, uint8_t bits) {
  return (kCharClass[static_cast<unsigned char>(c)] & bits) != 0;
}

// --- keywords -------------------------------------------------------------------------------

struct Keyword {
  std::string_view name;
  TokenKind kind = TokenKind::Identifier;
  uint16_t command = 0;
};

constexpr Keyword kControlKeywords[] = {
    {"if", TokenKind::If},
    {"elif", TokenKind::Elif},
    {"else", TokenKind::Else},
    {"while", TokenKind::While},
    {"for", TokenKind::For},
    {"in", TokenKind::In},
    {"not", TokenKind::Not},
    {"and", TokenKind::And},
    {"or", TokenKind::Or},
    {"True", TokenKind::True},
    {"False", TokenKind::False},
    {"break", TokenKind::Break},
    {"continue", TokenKind::Continue},
    {"pass", TokenKind::Pass},
};

/// Open-addressing table of the control keywords and the command table's names, built once per
/// lex() call (a few dozen entries): the lookup of an identifier allocates nothing and is
/// skipped outright when its length matches no keyword.
class KeywordTable {
public:
  explicit KeywordTable(const CommandTable& commands) {
    const size_t count = std::size(kControlKeywords) + commands.all().size();
    size_t capacity = 64;
    while (capacity < 2 * count) {
      capacity *= 2;
    }
    slots_.resize(capacity);
    mask_ = static_cast<uint32_t>(capacity - 1);
    for (const Keyword& keyword : kControlKeywords) {
      insert(keyword);
    }
    // Control keywords are fixed: a profile cannot turn 'if' into a command.
    const auto& all = commands.all();
    for (size_t i = 0; i < all.size(); ++i) {
      insert(Keyword{all[i].name, all[i].tokenKind(), static_cast<uint16_t>(i)});
    }
  }

  const Keyword* find(std::string_view word) const {
    if (word.size() < minLength_ || word.size() > maxLength_) {
      return nullptr;
    }
    for (uint32_t slot = hash(word) & mask_;; slot = (slot + 1) & mask_) {
      const Keyword& entry = slots_[slot];
      if (entry.name.empty()) {
        return nullptr;
      }
      if (entry.name.size() == word.size() && sameBytes(entry.name, word)) {
        return &entry;
      }
    }
  }

private:
  // Keywords are short: a plain loop beats a call to memcmp.
  static bool sameBytes(std::string_view a, std::string_view b) {
    for (size_t i = 0; i < a.size(); ++i) {
      if (a[i] != b[i]) {
        return false;
      }
    }
    return true;
  }

  static uint32_t hash(std::string_view word) {
    const auto byte = [&](size_t i) {
      return static_cast<uint32_t>(static_cast<uint8_t>(word[i]));
    };
    uint32_t h = static_cast<uint32_t>(word.size()) * 0x9E3779B1U;
    h ^= byte(0) * 0x85EBCA6BU;
    h ^= byte(word.size() - 1) * 0xC2B2AE35U;
    h ^= byte(word.size() / 2) * 0x27D4EB2FU;
    return h ^ (h >> 15);
  }

  void insert(const Keyword& keyword) {
    if (keyword.name.empty() || find(keyword.name) != nullptr) {
      return;
    }
    uint32_t slot = hash(keyword.name) & mask_;
    while (!slots_[slot].name.empty()) {
      slot = (slot + 1) & mask_;
    }
    slots_[slot] = keyword;
    minLength_ = std::min(minLength_, keyword.name.size());
    maxLength_ = std::max(maxLength_, keyword.name.size());
  }

  std::vector<Keyword> slots_;
  uint32_t mask_ = 0;
  size_t minLength_ = SIZE_MAX;
  size_t maxLength_ = 0;
};

// --- text for messages ----------------------------------------------------------------------

/// A fragment of source for a message, shortened when long (a 1 MB token must not give a 1 MB
/// message). Callers pass ASCII words or cut at a character boundary.
std::string shortened(std::string_view text) {
  constexpr size_t kLimit = 40;
  if (text.size() <= kLimit) {
    return std::string(text);
  }
  size_t cut = 32;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) {
    --cut;
  }
  return std::string(text.substr(0, cut)) + "...";
}

std::string codePointName(uint32_t codePoint) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out = "U+";
  int digits = codePoint > 0xFFFF ? (codePoint > 0xFFFFF ? 6 : 5) : 4;
  for (int i = digits - 1; i >= 0; --i) {
    out += kHex[(codePoint >> (4 * i)) & 0xF];
  }
  return out;
}

std::string hexByte(unsigned char byte) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  return std::string("0x") + kHex[byte >> 4] + kHex[byte & 0xF];
}

uint32_t decodeUtf8(std::string_view text, size_t i, uint32_t length) {
  const auto byte = [&](size_t k) { return static_cast<uint32_t>(static_cast<uint8_t>(text[k])); };
  switch (length) {
  case 1:
    return byte(i);
  case 2:
    return ((byte(i) & 0x1F) << 6) | (byte(i + 1) & 0x3F);
  case 3:
    return ((byte(i) & 0x0F) << 12) | ((byte(i + 1) & 0x3F) << 6) | (byte(i + 2) & 0x3F);
  default:
    return ((byte(i) & 0x07) << 18) | ((byte(i + 1) & 0x3F) << 12) | ((byte(i + 2) & 0x3F) << 6) |
           (byte(i + 3) & 0x3F);
  }
}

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

/// A unit an LLM may glue to a number, and how to write the plain RCL number instead.
struct UnitSuffix {
  std::string_view name;
  double factor; // plain value = value * factor
  const char* what;
};

constexpr double kDegreesPerRadian = 57.29577951308232;

constexpr UnitSuffix kUnitSuffixes[] = {
    {"m", 1.0, "distances are plain numbers in metres"},
    {"cm", 0.01, "distances are plain numbers in metres"},
    {"mm", 0.001, "distances are plain numbers in metres"},
    {"deg", 1.0, "angles are plain numbers in degrees"},
    {"rad", kDegreesPerRadian, "angles are plain numbers in degrees"},
    {"s", 1.0, "times are plain numbers in seconds"},
    {"ms", 0.001, "times are plain numbers in seconds"},
};

const UnitSuffix* unitSuffix(std::string_view tail) {
  for (const UnitSuffix& unit : kUnitSuffixes) {
    if (unit.name == tail) {
      return &unit;
    }
  }
  return nullptr;
}

char closerOf(char opener) {
  return opener == '(' ? ')' : ']';
}
TokenKind closerKind(char opener) {
  return opener == '(' ? TokenKind::RParen : TokenKind::RBracket;
}

// --- the lexer ------------------------------------------------------------------------------

struct Indentation {
  uint32_t column = 0;    // tabs to the next multiple of 8
  uint32_t altColumn = 0; // tabs count 1: disagreeing orders mean inconsistent tabs
  TextRange whitespace;   // the leading whitespace of the physical line
};

struct Level {
  static constexpr uint32_t kNoAlias = UINT32_MAX;
  uint32_t column = 0;
  uint32_t altColumn = 0;
  // A column reported by L008 that now counts as this level (see the decisions above).
  uint32_t aliasColumn = kNoAlias;
  uint32_t aliasAltColumn = 0;

  bool matches(uint32_t c) const { return c == column || c == aliasColumn; }
  uint32_t highest() const { return aliasColumn == kNoAlias ? column : aliasColumn; }
};

struct OpenBracket {
  char opener; // '(' or '['
  uint32_t offset;
};

class Lexer {
public:
  Lexer(const SourceText& source, const CommandTable& commands, LexResult& out)
      : text_(source.text()), size_(source.size()), keywords_(commands), out_(out) {}

  void run();

private:
  // Scanning; each starts at pos_ and leaves pos_ after what it consumed.
  void measureIndentation();
  void lineEnd(uint32_t length);
  void comment();
  void identifier();
  void number();
  [[gnu::noinline]] void malformedNumber(uint32_t begin, uint32_t integerEnd, uint32_t prefixEnd);
  void string();
  [[gnu::noinline]] void unknownEscape(uint32_t backslash, uint32_t length);
  [[gnu::noinline]] void unterminatedString(uint32_t begin, uint32_t end, uint8_t flags);
  void openBracket(char opener, TokenKind kind);
  void closeBracket(char closer);
  void statementEnd(TokenKind kind); // ';' or ':'
  void simpleOperator(char c);       // , + - * / % = == < <= > >= !=
  [[gnu::noinline]] void illegal();
  bool curlyQuotedString(uint32_t begin, uint32_t length, char family);
  /// Reports the maximal run of invalid UTF-8 at `begin`; returns the offset after it.
  [[gnu::noinline]] uint32_t invalidUtf8(uint32_t begin);
  void finish();

  // Emission.
  [[gnu::always_inline]] void push(TokenKind kind, TextRange range, uint8_t flags = 0,
                                   uint16_t command = 0) {
    out_.tokens.push_back(Token{kind, flags, command, range});
  }
  /// Hands on a real token: starts its logical line (indentation) if it is the first.
  [[gnu::always_inline]] void token(TokenKind kind, uint32_t begin, uint32_t end, uint8_t flags = 0,
                                    uint16_t command = 0) {
    if (!lineHasToken_) [[unlikely]] {
      startLogicalLine();
    }
    hasJoinedLineEnd_ = false;
    push(kind, TextRange{begin, end}, flags, command);
    lastTokenEnd_ = end;
  }
  [[gnu::noinline]] void startLogicalLine() {
    lineHasToken_ = true;
    applyIndentation();
  }
  void applyIndentation();
  void checkTabs(Level& level, const Indentation& line);
  void reportMixedTabs(const Indentation& line);
  bool startsStatement(TokenKind kind, uint32_t end) const;
  /// Inside brackets, at the first token of a continuation line that starts a statement:
  /// closes the brackets (S008) and hands on the NEWLINE the joining swallowed.
  void endLineIfStatementStarts(TokenKind kind, uint32_t end);
  void reportUnclosed(const OpenBracket& bracket, uint32_t at);
  void closeUnclosedBrackets();

  Diagnostic* report(std::string_view code, TextRange range, std::string message,
                     std::string hint = {}, Phase phase = Phase::Lexical);
  static void addFix(Diagnostic* diagnostic, std::string title, TextRange range,
                     std::string newText) {
    if (diagnostic != nullptr) {
      diagnostic->fixes.push_back(FixIt{std::move(title), range, std::move(newText)});
    }
  }

  unsigned char byteAt(uint32_t i) const { return static_cast<unsigned char>(text_[i]); }
  bool isLineEndAt(uint32_t i) const {
    return text_[i] == '\n' || (text_[i] == '\r' && i + 1 < size_ && text_[i + 1] == '\n');
  }

  std::string_view text_;
  uint32_t size_;
  KeywordTable keywords_;
  LexResult& out_;
  uint32_t pos_ = 0;

  bool lineHasToken_ = false; // the current logical line has handed on a token
  Indentation indentation_;   // of the current physical line
  std::vector<Level> levels_;
  std::vector<OpenBracket> brackets_;
  // Inside brackets: the first line end after the last token, which joining swallowed. It is
  // handed on as the NEWLINE if the next line turns out to start a statement.
  TextRange joinedLineEnd_;
  bool hasJoinedLineEnd_ = false;
  uint32_t lastTokenEnd_ = 0;       // end of the last real token: where a missing closer goes
  uint64_t omittedDiagnostics_ = 0; // reported past kMaxLexDiagnostics
};

Diagnostic* Lexer::report(std::string_view code, TextRange range, std::string message,
                          std::string hint, Phase phase) {
  auto& diagnostics = out_.diagnostics;
  if (diagnostics.size() >= kMaxLexDiagnostics) {
    ++omittedDiagnostics_; // finish() reports the count
    return nullptr;
  }
  Diagnostic& d = diagnostics.emplace_back();
  d.phase = phase;
  d.severity = Severity::Error;
  d.code = std::string(code);
  d.range = range;
  d.message = std::move(message);
  d.hint = std::move(hint);
  return &d;
}

void Lexer::run() {
  out_.tokens.clear();
  out_.diagnostics.clear();
  // Typical RCL has about one token per 4 bytes; a regrowth of a large vector costs a copy and
  // fresh pages, while reserved but untouched capacity costs nothing.
  out_.tokens.reserve(size_ / 3 + 64);
  levels_.push_back(Level{});
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") {
    pos_ = 3;
  }
  measureIndentation();
  while (pos_ < size_) {
    const char c = text_[pos_];
    switch (c) {
    case ' ':
    case '\t':
    case '\f':
      do {
        ++pos_;
      } while (pos_ < size_ && text_[pos_] == ' ');
      break;
    case '\n':
      lineEnd(1);
      break;
    case '\r':
      if (pos_ + 1 < size_ && text_[pos_ + 1] == '\n') {
        lineEnd(2);
      } else {
        illegal();
      }
      break;
    case '#':
      comment();
      break;
    case '"':
    case '\'':
      string();
      break;
    case '.':
      if (pos_ + 1 < size_ && hasClass(text_[pos_ + 1], kDigit)) {
        number();
      } else {
        illegal();
      }
      break;
    case '(':
      openBracket('(', TokenKind::LParen);
      break;
    case '[':
      openBracket('[', TokenKind::LBracket);
      break;
    case ')':
    case ']':
      closeBracket(c);
      break;
    case ';':
      statementEnd(TokenKind::Semicolon);
      break;
    case ':':
      statementEnd(TokenKind::Colon);
      break;
    case ',':
    case '+':
    case '-':
    case '*':
    case '/':
    case '%':
    case '=':
    case '<':
    case '>':
      simpleOperator(c);
      break;
    case '!':
      if (pos_ + 1 < size_ && text_[pos_ + 1] == '=') {
        simpleOperator(c);
      } else {
        illegal();
      }
      break;
    default:
      if (hasClass(c, kDigit)) {
        number();
      } else if (hasClass(c, kIdentStart)) {
        identifier();
      } else {
        illegal();
      }
      break;
    }
  }
  finish();
}

void Lexer::simpleOperator(char c) {
  const bool withEqual = pos_ + 1 < size_ && text_[pos_ + 1] == '=';
  TokenKind kind = TokenKind::Comma;
  switch (c) {
  case '+':
    kind = TokenKind::Plus;
    break;
  case '-':
    kind = TokenKind::Minus;
    break;
  case '*':
    kind = TokenKind::Star;
    break;
  case '/':
    kind = TokenKind::Slash;
    break;
  case '%':
    kind = TokenKind::Percent;
    break;
  case '=':
    kind = withEqual ? TokenKind::EqualEqual : TokenKind::Assign;
    break;
  case '<':
    kind = withEqual ? TokenKind::LessEqual : TokenKind::Less;
    break;
  case '>':
    kind = withEqual ? TokenKind::GreaterEqual : TokenKind::Greater;
    break;
  case '!':
    kind = TokenKind::NotEqual;
    break;
  default:
    break;
  }
  const uint32_t length = withEqual && (c == '=' || c == '<' || c == '>' || c == '!') ? 2 : 1;
  token(kind, pos_, pos_ + length);
  pos_ += length;
}

// --- layout ---------------------------------------------------------------------------------

void Lexer::measureIndentation() {
  uint32_t p = pos_;
  uint32_t column = 0;
  uint32_t alt = 0;
  for (; p < size_; ++p) {
    const char c = text_[p];
    if (c == ' ') {
      ++column;
      ++alt;
    } else if (c == '\t') {
      column = (column / 8 + 1) * 8;
      ++alt;
    } else if (c == '\f') {
      column = 0;
      alt = 0;
    } else {
      break;
    }
  }
  indentation_ = Indentation{column, alt, TextRange{pos_, p}};
  pos_ = p;
}

void Lexer::lineEnd(uint32_t length) {
  const TextRange range{pos_, pos_ + length};
  if (brackets_.empty()) {
    if (lineHasToken_) {
      push(TokenKind::Newline, range);
      lineHasToken_ = false;
    }
  } else if (!hasJoinedLineEnd_) {
    joinedLineEnd_ = range;
    hasJoinedLineEnd_ = true;
  }
  pos_ += length;
  measureIndentation();
}

void Lexer::applyIndentation() {
  const Indentation& line = indentation_;
  const TextRange at{line.whitespace.end, line.whitespace.end};
  Level* top = &levels_.back();
  if (top->matches(line.column)) {
    checkTabs(*top, line);
    return;
  }
  if (line.column > top->highest()) {
    // CPython: an indent must also be an indent when tabs count 1.
    if (line.altColumn <= top->altColumn) {
      reportMixedTabs(line);
    }
    levels_.push_back(Level{line.column, line.altColumn});
    push(TokenKind::Indent, line.whitespace);
    return;
  }
  uint32_t innerColumn = Level::kNoAlias;
  while (levels_.size() > 1 && line.column < levels_.back().column) {
    innerColumn = levels_.back().column;
    levels_.pop_back();
    push(TokenKind::Dedent, at);
  }
  top = &levels_.back();
  if (top->matches(line.column)) {
    checkTabs(*top, line);
    return;
  }
  // Between two levels: dedent to the enclosing one (done above) and remember the column.
  const auto spaces = [](uint32_t n) {
    return n == 0 ? std::string("no indentation") : std::to_string(n) + " spaces";
  };
  std::string hint = "use " + spaces(top->column) + " to line up with the enclosing block";
  if (innerColumn != Level::kNoAlias) {
    hint += ", or " + spaces(innerColumn) + " to stay in the inner block";
  }
  Diagnostic* d = report(codes::InconsistentDedent, line.whitespace,
                         "unindent does not match any outer indentation level", std::move(hint));
  addFix(d,
         top->column == 0 ? std::string("Remove the indentation")
                          : "Indent with " + spaces(top->column),
         line.whitespace, std::string(top->column, ' '));
  if (innerColumn != Level::kNoAlias) {
    addFix(d, "Indent with " + spaces(innerColumn), line.whitespace, std::string(innerColumn, ' '));
  }
  top->aliasColumn = line.column;
  top->aliasAltColumn = line.altColumn;
}

void Lexer::checkTabs(Level& level, const Indentation& line) {
  uint32_t& expected = line.column == level.column ? level.altColumn : level.aliasAltColumn;
  if (line.altColumn == expected) {
    return;
  }
  reportMixedTabs(line);
  // Adopt the line's way of indenting so the rest of the block is not reported again.
  expected = line.altColumn;
}

void Lexer::reportMixedTabs(const Indentation& line) {
  report(codes::MixedTabsSpaces, line.whitespace,
         "inconsistent use of tabs and spaces in indentation",
         "indent with spaces only (or tabs only); a tab counts as 8 columns here");
}

bool Lexer::startsStatement(TokenKind kind, uint32_t end) const {
  switch (kind) {
  case TokenKind::If:
  case TokenKind::Elif:
  case TokenKind::Else:
  case TokenKind::While:
  case TokenKind::For:
  case TokenKind::Break:
  case TokenKind::Continue:
  case TokenKind::Pass:
  case TokenKind::Command0:
  case TokenKind::Command1:
  case TokenKind::Command3:
    return true;
  case TokenKind::Identifier: {
    uint32_t p = end;
    while (p < size_ && (text_[p] == ' ' || text_[p] == '\t' || text_[p] == '\f')) {
      ++p;
    }
    return p < size_ && text_[p] == '=' && (p + 1 == size_ || text_[p + 1] != '=');
  }
  default:
    return false;
  }
}

void Lexer::reportUnclosed(const OpenBracket& bracket, uint32_t at) {
  const char closer = closerOf(bracket.opener);
  Diagnostic* d = report(codes::UnclosedBracket, TextRange{bracket.offset, bracket.offset + 1},
                         std::string("'") + bracket.opener + "' was never closed",
                         std::string("add '") + closer + "'", Phase::Syntactic);
  addFix(d, std::string("Insert '") + closer + "'", TextRange{at, at}, std::string(1, closer));
}

void Lexer::closeUnclosedBrackets() {
  const uint32_t at = lastTokenEnd_;
  while (!brackets_.empty()) {
    const OpenBracket bracket = brackets_.back();
    brackets_.pop_back();
    reportUnclosed(bracket, at);
    push(closerKind(bracket.opener), TextRange{at, at}, TokenSynthetic | TokenHasError);
  }
}

void Lexer::finish() {
  if (!brackets_.empty()) {
    closeUnclosedBrackets();
  }
  if (lineHasToken_) {
    if (hasJoinedLineEnd_) {
      push(TokenKind::Newline, joinedLineEnd_);
    } else {
      push(TokenKind::Newline, TextRange{size_, size_}, TokenSynthetic);
    }
  }
  while (levels_.size() > 1) {
    levels_.pop_back();
    push(TokenKind::Dedent, TextRange{size_, size_}, TokenSynthetic);
  }
  push(TokenKind::EndOfFile, TextRange{size_, size_});
  if (omittedDiagnostics_ > 0) {
    // Like the DiagnosticCap's summary (diagnostics/diagnostic.h): an info at the end of file.
    Diagnostic& d = out_.diagnostics.emplace_back();
    d.phase = Phase::Lexical;
    d.severity = Severity::Info;
    d.code = std::string(codes::TooManyErrors);
    d.range = TextRange{size_, size_};
    d.message =
        "too many lexical errors: " + std::to_string(omittedDiagnostics_) + " more not shown";
    d.hint = "fix the problems shown and check again to see the rest";
  }
}

// --- tokens ---------------------------------------------------------------------------------

void Lexer::comment() {
  uint32_t p = pos_ + 1;
  while (p < size_) {
    const unsigned char c = byteAt(p);
    if (c < 0x80) {
      if (c == '\n' || (c == '\r' && p + 1 < size_ && text_[p + 1] == '\n')) {
        break;
      }
      ++p;
      continue;
    }
    const uint32_t length = utf8SequenceLength(text_, p);
    p = length == 0 ? invalidUtf8(p) : p + length;
  }
  pos_ = p;
}

void Lexer::identifier() {
  const uint32_t begin = pos_;
  uint32_t p = begin + 1;
  while (p < size_ && hasClass(text_[p], kIdentPart)) {
    ++p;
  }
  pos_ = p;
  TokenKind kind = TokenKind::Identifier;
  uint16_t command = 0;
  if (const Keyword* keyword = keywords_.find(text_.substr(begin, p - begin))) {
    kind = keyword->kind;
    command = keyword->command;
  }
  endLineIfStatementStarts(kind, p);
  token(kind, begin, p, 0, command);
}

void Lexer::endLineIfStatementStarts(TokenKind kind, uint32_t end) {
  if (hasJoinedLineEnd_ && !brackets_.empty() && startsStatement(kind, end)) {
    // A statement on a continuation line: the brackets before it were never closed.
    closeUnclosedBrackets();
    push(TokenKind::Newline, joinedLineEnd_);
    hasJoinedLineEnd_ = false;
    lineHasToken_ = false;
  }
}

void Lexer::number() {
  const uint32_t begin = pos_;
  uint32_t p = begin;
  while (p < size_ && hasClass(text_[p], kDigit)) {
    ++p;
  }
  const uint32_t integerEnd = p;
  if (p < size_ && text_[p] == '.') {
    ++p;
    while (p < size_ && hasClass(text_[p], kDigit)) {
      ++p;
    }
  }
  if (p < size_ && (hasClass(text_[p], kNumberWord) || text_[p] == '%')) [[unlikely]] {
    malformedNumber(begin, integerEnd, p);
    return;
  }
  pos_ = p;
  token(TokenKind::Number, begin, p);
}

void Lexer::malformedNumber(uint32_t begin, uint32_t integerEnd, uint32_t prefixEnd) {
  const bool hasPoint = prefixEnd > integerEnd;
  uint32_t p = prefixEnd;
  bool hasExponent = false;
  if (p < size_ && (text_[p] == 'e' || text_[p] == 'E')) {
    uint32_t q = p + 1;
    if (q < size_ && (text_[q] == '+' || text_[q] == '-')) {
      ++q;
    }
    if (q < size_ && hasClass(text_[q], kDigit)) {
      hasExponent = true;
      while (q < size_ && hasClass(text_[q], kDigit)) {
        ++q;
      }
      p = q;
    }
  }
  const uint32_t tailBegin = p;
  uint32_t points = hasPoint ? 1 : 0;
  while (p < size_ && hasClass(text_[p], kNumberWord)) {
    points += text_[p] == '.' ? 1 : 0;
    ++p;
  }
  // '%' glued to a number with nothing after it to take the modulo of: a unit, as in 50%.
  bool percent = false;
  if (!hasExponent && p == tailBegin && p < size_ && text_[p] == '%') {
    uint32_t q = p + 1;
    while (q < size_ && (text_[q] == ' ' || text_[q] == '\t')) {
      ++q;
    }
    const char next = q < size_ ? text_[q] : '\n';
    if (next == ';' || next == ',' || next == ')' || next == ']' || next == ':' || next == '#' ||
        next == '\n' || next == '\r') {
      percent = true;
      ++p;
    }
  }
  pos_ = p;
  const std::string_view word = text_.substr(begin, p - begin);
  const std::string_view tail = text_.substr(tailBegin, p - tailBegin);
  const TextRange range{begin, p};
  if (tail.empty() && !hasExponent) {
    token(TokenKind::Number, begin, p); // a valid number before a modulo '%'
    return;
  }
  const std::string quoted = "'" + shortened(word) + "'";
  const std::string malformed = "malformed number " + quoted;
  const std::string prefixText(word.substr(0, numberPrefixLength(word)));

  if (points >= 2) {
    report(codes::NumberTwoPoints, range, malformed + ": more than one decimal point",
           "a number has at most one '.': write " + shortened(prefixText) + ", or \"" +
               shortened(word) + "\" if you meant text");
    token(TokenKind::Number, begin, p, TokenHasError);
    return;
  }
  if (percent) {
    report(codes::MalformedNumber, range, malformed,
           "RCL numbers have no '%': write the plain number " + shortened(prefixText));
    token(TokenKind::Number, begin, p, TokenHasError);
    return;
  }
  if (hasExponent) {
    double value = 0.0;
    const auto [end, error] =
        std::from_chars(word.data(), word.data() + (tailBegin - begin), value);
    const double magnitude = value < 0 ? -value : value;
    const bool writable = error == std::errc() && tail.empty() &&
                          (magnitude == 0 || (magnitude >= 1e-9 && magnitude < 1e16));
    if (writable) {
      const std::string plain = numberText(value);
      Diagnostic* d = report(codes::MalformedNumber, range, malformed,
                             "RCL has no exponent notation: write " + plain);
      addFix(d, "Write " + plain, range, plain);
    } else {
      report(codes::MalformedNumber, range, malformed,
             "RCL has no exponent notation: write the number out in digits");
    }
    token(TokenKind::Number, begin, p, TokenHasError);
    return;
  }
  if (const UnitSuffix* unit = unitSuffix(tail)) {
    const bool radians = unit->factor == kDegreesPerRadian;
    const std::string plain = numberText(numberValue(word) * unit->factor, radians ? 2 : 6);
    std::string hint = std::string("RCL numbers have no units: ") + unit->what;
    if (plain.empty()) { // too many digits for a double
      report(codes::MalformedNumber, range, malformed, std::move(hint));
    } else {
      Diagnostic* d =
          report(codes::MalformedNumber, range, malformed, hint + ", write " + shortened(plain));
      addFix(d, "Write " + shortened(plain), range, plain);
    }
    token(TokenKind::Number, begin, p, TokenHasError);
    return;
  }
  const std::string_view integerPart = text_.substr(begin, integerEnd - begin);
  const char base = tail[0] | 0x20;
  if (!hasPoint && integerPart == "0" && tail.size() > 1 &&
      (base == 'x' || base == 'b' || base == 'o')) {
    const char* name = base == 'x' ? "hexadecimal" : base == 'b' ? "binary" : "octal";
    const int radix = base == 'x' ? 16 : base == 'b' ? 2 : 8;
    std::string hint = std::string("RCL has no ") + name + " numbers: write the decimal value";
    uint64_t value = 0;
    const auto digits = tail.substr(1);
    const auto [end, error] =
        std::from_chars(digits.data(), digits.data() + digits.size(), value, radix);
    Diagnostic* d = nullptr;
    if (error == std::errc() && end == digits.data() + digits.size()) {
      const std::string decimal = std::to_string(value);
      d = report(codes::MalformedNumber, range, malformed, hint + " " + decimal);
      addFix(d, "Write " + decimal, range, decimal);
    } else {
      report(codes::MalformedNumber, range, malformed, hint);
    }
    token(TokenKind::Number, begin, p, TokenHasError);
    return;
  }
  bool onlyHex = true;
  bool onlyDigitsAndUnderscores = tail[0] == '_';
  for (const char c : tail) {
    onlyHex = onlyHex && hasClass(c, kHexLetter);
    onlyDigitsAndUnderscores = onlyDigitsAndUnderscores && (c == '_' || hasClass(c, kDigit));
  }
  if (onlyDigitsAndUnderscores) {
    std::string plain;
    for (const char c : word) {
      if (c != '_') {
        plain += c;
      }
    }
    Diagnostic* d = report(codes::MalformedNumber, range, malformed,
                           "RCL numbers have no '_' separators: write " + shortened(plain));
    addFix(d, "Write " + shortened(plain), range, plain);
    token(TokenKind::Number, begin, p, TokenHasError);
    return;
  }
  if (hasPoint || onlyHex) {
    report(codes::MalformedNumber, range, malformed,
           "a number is digits with at most one '.': remove the letters, or if it is a name, "
           "start it with a letter");
    token(TokenKind::Number, begin, p, TokenHasError);
    return;
  }
  // A digit run with a name's tail: a name that starts with a digit.
  const std::string suggestion = std::string(tail) + std::string(integerPart);
  report(codes::InvalidIdentifier, range,
         "invalid identifier " + quoted + ": a name cannot start with a digit",
         "rename it to start with a letter or '_', e.g. '" + shortened(suggestion) + "'");
  endLineIfStatementStarts(TokenKind::Identifier, p);
  token(TokenKind::Identifier, begin, p, TokenHasError);
}

void Lexer::string() {
  const uint32_t begin = pos_;
  const char quote = text_[begin];
  uint8_t flags = 0;
  uint32_t p = begin + 1;
  while (p < size_) {
    const unsigned char c = byteAt(p);
    if (c == static_cast<unsigned char>(quote)) {
      pos_ = p + 1;
      token(TokenKind::String, begin, pos_, flags);
      return;
    }
    if (c == '\n' || (c == '\r' && p + 1 < size_ && text_[p + 1] == '\n')) {
      break;
    }
    if (c == '\\') {
      if (p + 1 == size_ || isLineEndAt(p + 1)) {
        ++p; // a backslash before the line end: part of the unterminated string
        continue;
      }
      const unsigned char e = byteAt(p + 1);
      if (e == '\\' || e == '"' || e == '\'' || e == 'n' || e == 't' || e == 'r') {
        p += 2;
        continue;
      }
      uint32_t length = 1;
      if (e >= 0x80) {
        length = utf8SequenceLength(text_, p + 1);
        if (length == 0) {
          ++p; // the invalid bytes after it are reported as such, next round
          continue;
        }
      }
      unknownEscape(p, length);
      flags |= TokenHasError;
      p += 1 + length;
      continue;
    }
    if (c >= 0x80) {
      const uint32_t length = utf8SequenceLength(text_, p);
      if (length == 0) {
        p = invalidUtf8(p);
        flags |= TokenHasError;
      } else {
        p += length;
      }
      continue;
    }
    ++p;
  }
  unterminatedString(begin, p, flags);
}

void Lexer::unknownEscape(uint32_t backslash, uint32_t length) {
  const unsigned char e = byteAt(backslash + 1);
  const std::string shown =
      e < 0x20 || e == 0x7F ? codePointName(e) : std::string(text_.substr(backslash + 1, length));
  Diagnostic* d = report(codes::UnknownEscape, TextRange{backslash, backslash + 1 + length},
                         "unknown escape '\\" + shown + "' in string",
                         "the escapes are \\\\ \\\" \\' \\n \\t \\r; write \\\\ for a backslash");
  addFix(d, "Escape the backslash", TextRange{backslash, backslash}, "\\");
}

void Lexer::unterminatedString(uint32_t begin, uint32_t end, uint8_t flags) {
  const char quote = text_[begin];
  // Unterminated: the string ends at the end of its line. Guess where the closing quote goes:
  // before a trailing ';' and the closers of brackets opened before the string.
  uint32_t insertAt = end;
  size_t depth = brackets_.size();
  while (insertAt > begin + 1) {
    const char last = text_[insertAt - 1];
    if (last == ' ' || last == '\t' || last == ';') {
      --insertAt;
    } else if (depth > 0 && last == closerOf(brackets_[depth - 1].opener)) {
      --depth;
      --insertAt;
    } else {
      break;
    }
  }
  const std::string quoteText(1, quote);
  Diagnostic* d = report(codes::UnterminatedString, TextRange{begin, end},
                         "unterminated string: missing closing " + quoteText,
                         "end the string with " + quoteText +
                             " on the same line; a string cannot "
                             "span lines");
  addFix(d, "Insert the closing " + quoteText, TextRange{insertAt, insertAt}, quoteText);
  pos_ = end;
  token(TokenKind::String, begin, end, flags | TokenHasError);
  while (!brackets_.empty()) {
    push(closerKind(brackets_.back().opener), TextRange{end, end}, TokenSynthetic);
    brackets_.pop_back();
  }
  push(TokenKind::Semicolon, TextRange{end, end}, TokenSynthetic);
}

void Lexer::openBracket(char opener, TokenKind kind) {
  token(kind, pos_, pos_ + 1);
  brackets_.push_back(OpenBracket{opener, pos_});
  ++pos_;
}

void Lexer::closeBracket(char closer) {
  const uint32_t at = pos_;
  const TextRange range{at, at + 1};
  ++pos_;
  const char opener = closer == ')' ? '(' : '[';
  const std::string closerText(1, closer);
  if (brackets_.empty()) {
    Diagnostic* d =
        report(codes::UnmatchedBracket, range, "unmatched '" + closerText + "'",
               "remove it, or add the missing '" + std::string(1, opener) + "' before it",
               Phase::Syntactic);
    addFix(d, "Remove '" + closerText + "'", range, "");
    return;
  }
  const OpenBracket innermost = brackets_.back();
  if (innermost.opener == opener) {
    brackets_.pop_back();
    token(closerKind(opener), at, at + 1);
    return;
  }
  if (brackets_.size() >= 2 && brackets_[brackets_.size() - 2].opener == opener) {
    // "[(1, 2]": the '(' was never closed and the ']' closes the '['.
    brackets_.pop_back();
    reportUnclosed(innermost, lastTokenEnd_);
    push(closerKind(innermost.opener), TextRange{lastTokenEnd_, lastTokenEnd_},
         TokenSynthetic | TokenHasError);
    brackets_.pop_back();
    token(closerKind(opener), at, at + 1);
    return;
  }
  brackets_.pop_back();
  const std::string expected(1, closerOf(innermost.opener));
  Diagnostic* d = report(codes::MismatchedBracket, range,
                         "closing '" + closerText + "' does not match '" +
                             std::string(1, innermost.opener) + "'",
                         "change it to '" + expected + "'", Phase::Syntactic);
  if (d != nullptr) {
    d->related.push_back(RelatedLocation{TextRange{innermost.offset, innermost.offset + 1},
                                         "'" + std::string(1, innermost.opener) + "' opened here"});
  }
  addFix(d, "Change to '" + expected + "'", range, expected);
  token(closerKind(innermost.opener), at, at + 1, TokenHasError);
}

void Lexer::statementEnd(TokenKind kind) {
  // ';' and ':' never appear inside brackets in RCL: the brackets were never closed.
  if (!brackets_.empty()) {
    closeUnclosedBrackets();
  }
  token(kind, pos_, pos_ + 1);
  ++pos_;
}

uint32_t Lexer::invalidUtf8(uint32_t begin) {
  uint32_t p = begin;
  while (p < size_ && byteAt(p) >= 0x80 && utf8SequenceLength(text_, p) == 0) {
    ++p;
  }
  std::string bytes;
  for (uint32_t i = begin; i < p && i < begin + 4; ++i) {
    bytes += (i == begin ? "" : " ") + hexByte(byteAt(i));
  }
  if (p - begin > 4) {
    bytes += " ...";
  }
  const bool one = p - begin == 1;
  Diagnostic* d = report(codes::InvalidUtf8, TextRange{begin, p},
                         std::string("invalid UTF-8: ") + (one ? "the byte " : "the bytes ") +
                             bytes + (one ? " is not" : " are not") + " valid UTF-8 text",
                         "save the file as UTF-8, or remove these bytes");
  addFix(d, one ? "Remove the byte" : "Remove the bytes", TextRange{begin, p}, "");
  return p;
}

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
    const uint32_t n = utf8SequenceLength(text_, p);
    if (n == 0) {
      ++p;
      continue;
    }
    if (n == 3 && curlyQuoteFamily(decodeUtf8(text_, p, 3)) == family) {
      closeEnd = p + 3;
      break;
    }
    p += n;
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
  // Invalid UTF-8 inside is its own error, reported like in a normal string.
  for (uint32_t i = begin + length; i < closeEnd - closeLength;) {
    const uint32_t n = byteAt(i) < 0x80 ? 1 : utf8SequenceLength(text_, i);
    i = n == 0 ? invalidUtf8(i) : i + n;
  }
  pos_ = closeEnd;
  token(TokenKind::String, begin, closeEnd, TokenHasError);
  return true;
}

void Lexer::illegal() {
  const uint32_t begin = pos_;
  const unsigned char c = byteAt(begin);
  if (c >= 0x80) {
    const uint32_t length = utf8SequenceLength(text_, begin);
    if (length == 0) {
      pos_ = invalidUtf8(begin);
      return;
    }
    const uint32_t codePoint = decodeUtf8(text_, begin, length);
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
      addFix(d, "Remove it", range, "");
    }
    pos_ = end;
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
    replace = true;
    replacement = std::string(count, '"');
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
  case '\r':
    hint = "a carriage return without a line feed: lines end with LF or CRLF";
    replace = true;
    replacement = std::string(count, '\n');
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
    const std::string title =
        c == '\r' ? std::string("Replace with a line break") : "Replace with '" + replacement + "'";
    addFix(d, title, range, std::move(replacement));
  } else {
    addFix(d, count == 1 ? "Remove it" : "Remove them", range, "");
  }
  pos_ = end;
}

} // namespace

LexResult lex(const SourceText& source, const CommandTable& commands) {
  LexResult out;
  Lexer(source, commands, out).run();
  return out;
}

void lexInto(const SourceText& source, LexResult& out, const CommandTable& commands) {
  Lexer(source, commands, out).run();
}

} // namespace rcl
