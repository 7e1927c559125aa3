// The formatter walks the tokens once, writing each as spelt and choosing only what lies
// between them: a space or not (spacing.h), a line break, the indentation, the comments
// (comments.h) and blank lines. Layout tokens (NEWLINE, INDENT, DEDENT) give the structure;
// they are never written as such.
#include "format/formatter.h"

#include "format/spacing.h"
#include "lexer/comments.h"

#include <algorithm>
#include <climits>
#include <span>
#include <string_view>
#include <vector>

namespace rcl {

namespace {

constexpr int kIndentWidth = 4;
/// Lines that continue a bracketed expression (only after a comment inside the brackets) are
/// indented two levels deeper, so they never line up with a block's body.
constexpr int kContinuationIndent = 2 * kIndentWidth;

bool hasLexicalOrSyntaxError(const Compilation& compilation) {
  for (const Diagnostic& d : compilation.parse().diagnostics) {
    if (d.severity == Severity::Error) {
      return true;
    }
  }
  return std::ranges::any_of(compilation.parse().tokens,
                             [](const Token& t) { return t.hasError(); });
}

std::string_view trimRight(std::string_view text) {
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\f')) {
    text.remove_suffix(1);
  }
  return text;
}

class Formatter {
public:
  explicit Formatter(const Compilation& compilation)
      : source_(compilation.source()), tokens_(compilation.parse().tokens),
        comments_(findComments(source_, tokens_)) {}

  std::string run() {
    out_.reserve(source_.size() + source_.size() / 8);
    size_t nextComment = 0;
    for (size_t i = 0; i < tokens_.size(); ++i) {
      const Token& token = tokens_[i];
      while (nextComment < comments_.size() &&
             comments_[nextComment].range.begin < token.range.begin) {
        comment(comments_[nextComment++], i);
      }
      switch (token.kind) {
      case TokenKind::EndOfFile:
        break;
      case TokenKind::Newline:
        endLine();
        if (sameLineBlock_) {
          // `if c: a; b;` was written as an indented block; its line ends here.
          --level_;
          sameLineBlock_ = false;
        }
        break;
      case TokenKind::Indent:
        ++level_;
        columns_.push_back(columnOf(token.range.end));
        break;
      case TokenKind::Dedent:
        --level_;
        if (columns_.size() > 1) {
          columns_.pop_back();
        }
        break;
      default:
        significant(i);
        break;
      }
    }
    endLine();
    return std::move(out_);
  }

private:
  void significant(size_t i) {
    const Token& token = tokens_[i];
    if (breakBeforeNext_) {
      endLine();
      breakBeforeNext_ = false;
    }
    const bool unary = (token.kind == TokenKind::Minus || token.kind == TokenKind::Plus) &&
                       !endsOperand(previous_);
    if (!lineOpen_) {
      startLine(token.range.begin);
    } else if (spaceBetween(previous_, previousUnary_, token.kind)) {
      out_ += ' ';
    }
    out_ += source_.slice(token.range);
    lastLine_ = source_.lineOf(token.range.end);
    previous_ = token.kind;
    previousUnary_ = unary;
    lineEndsHeader_ = token.kind == TokenKind::Colon;
    commentLevelCap_ = INT_MAX;

    switch (token.kind) {
    case TokenKind::LParen:
    case TokenKind::LBracket:
      ++brackets_;
      break;
    case TokenKind::RParen:
    case TokenKind::RBracket:
      brackets_ = std::max(0, brackets_ - 1);
      break;
    case TokenKind::Semicolon:
    case TokenKind::Colon: {
      // One statement per line: more on this logical line goes on a line of its own, and a
      // same-line body (`while c: a;`) becomes an indented block.
      const bool more = i + 1 < tokens_.size() && !isLayout(tokens_[i + 1].kind);
      if (more && brackets_ == 0) {
        breakBeforeNext_ = true;
        if (token.kind == TokenKind::Colon) {
          ++level_;
          sameLineBlock_ = true;
        }
      }
      break;
    }
    default:
      break;
    }
  }

  void comment(const Comment& comment, size_t nextToken) {
    const std::string_view text = trimRight(source_.slice(comment.range));
    if (brackets_ > 0) {
      // Inside brackets a line break is no token, and a comment runs to the end of its line,
      // so every comment ends the line it is on and the expression continues below.
      if (lineOpen_) {
        out_ += "  ";
      } else {
        startLine(comment.range.begin);
      }
      out_ += text;
      lastLine_ = source_.lineOf(comment.range.begin);
      endLine();
      return;
    }
    if (comment.trailing && lineOpen_) {
      out_ += "  ";
      out_ += text;
      lastLine_ = source_.lineOf(comment.range.begin);
      return;
    }
    endLine();
    const int saved = level_;
    level_ = ownLineCommentLevel(comment, nextToken);
    startLine(comment.range.begin);
    out_ += text;
    lastLine_ = source_.lineOf(comment.range.begin);
    lineEndsHeader_ = false;
    endLine();
    level_ = saved;
  }

  /// A comment on a line of its own right after a block header belongs to the block. One
  /// before a dedent stays in the innermost block its column still reaches, so a note after a
  /// block's last statement stays with it; comments of one gap never move inwards again.
  int ownLineCommentLevel(const Comment& comment, size_t nextToken) {
    int indents = 0;
    int dedents = 0;
    for (size_t j = nextToken;
         j < tokens_.size() && isLayout(tokens_[j].kind) && tokens_[j].kind != TokenKind::EndOfFile;
         ++j) {
      indents += tokens_[j].kind == TokenKind::Indent ? 1 : 0;
      dedents += tokens_[j].kind == TokenKind::Dedent ? 1 : 0;
    }
    int level = level_;
    if (indents > 0) {
      level = level_ + 1;
    } else if (dedents > 0) {
      const uint32_t column = columnOf(comment.range.begin);
      level = std::max(0, level_ - dedents);
      for (int k = level_; k > level_ - dedents && k > 0; --k) {
        if (static_cast<size_t>(k) < columns_.size() &&
            columns_[static_cast<size_t>(k)] <= column) {
          level = k;
          break;
        }
      }
    }
    level = std::min(level, commentLevelCap_);
    commentLevelCap_ = level;
    return level;
  }

  void startLine(uint32_t offset) {
    const uint32_t line = source_.lineOf(offset);
    // Blank lines: at most one, and none at the start of the file, inside brackets or right
    // after a block header.
    if (!out_.empty() && !afterHeader_ && brackets_ == 0 && hasLastLine() && line > lastLine_ + 1) {
      out_ += '\n';
    }
    const int indent =
        std::max(0, level_) * kIndentWidth + (brackets_ > 0 ? kContinuationIndent : 0);
    out_.append(static_cast<size_t>(indent), ' ');
    lineOpen_ = true;
    afterHeader_ = false;
  }

  void endLine() {
    if (!lineOpen_) {
      return;
    }
    out_ += '\n';
    lineOpen_ = false;
    afterHeader_ = lineEndsHeader_;
  }

  bool hasLastLine() const { return lastLine_ != kNoLine; }

  /// The column of `offset` as the lexer measures indentation: a tab advances to the next
  /// multiple of 8, a form feed starts again at 0.
  uint32_t columnOf(uint32_t offset) const {
    const uint32_t line0 = source_.lineOf(offset);
    const std::string_view text = source_.text();
    uint32_t column = 0;
    for (uint32_t p = source_.columnOneOffset(line0); p < offset; ++p) {
      if (text[p] == '\t') {
        column = (column / 8 + 1) * 8;
      } else if (text[p] == '\f') {
        column = 0;
      } else {
        ++column;
      }
    }
    return column;
  }

  static constexpr uint32_t kNoLine = UINT32_MAX;

  const SourceText& source_;
  std::span<const Token> tokens_;
  std::vector<Comment> comments_;
  std::string out_;

  int level_ = 0;
  std::vector<uint32_t> columns_{0}; // the source column of each open block, outermost first
  int brackets_ = 0;
  bool lineOpen_ = false;
  bool lineEndsHeader_ = false;
  bool afterHeader_ = false;
  bool breakBeforeNext_ = false;
  bool sameLineBlock_ = false;
  int commentLevelCap_ = INT_MAX;
  uint32_t lastLine_ = kNoLine;
  TokenKind previous_ = TokenKind::Semicolon; // as if after a statement: a '-' first is unary
  bool previousUnary_ = false;
};

} // namespace

std::optional<std::string> formatSource(const Compilation& compilation) {
  if (hasLexicalOrSyntaxError(compilation)) {
    return std::nullopt;
  }
  return Formatter(compilation).run();
}

} // namespace rcl
