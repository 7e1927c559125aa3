#include "parser/fix_edits.h"

#include "parser/parser.h"
#include "parser/statement_walk.h"

#include <algorithm>

namespace rcl {

namespace {

/// A fix-it longer than this is a rewrite to describe in words, not an edit to apply blind.
constexpr size_t kMaxRewrite = 400;
/// Blocks scanned for fixes are at most this many tokens; a larger one gets no fix.
constexpr size_t kMaxBlockTokens = 20000;

thread_local bool tChecking = false;

} // namespace

bool parsesAsRcl(std::string_view text, const CommandTable& commands) {
  if (tChecking || text.size() > kMaxRewrite) {
    return false;
  }
  tChecking = true;
  const SourceText source("<fix>", std::string(text));
  const ParseResult result = parse(source, commands);
  tChecking = false;
  return std::none_of(result.diagnostics.begin(), result.diagnostics.end(),
                      [](const Diagnostic& d) {
                        return d.phase == Phase::Syntactic && d.severity == Severity::Error;
                      });
}

StatementSpan statementSpan(const std::vector<Token>& tokens, size_t start) {
  StatementSpan span{start, start, start, false};
  const size_t end = walkStatement(tokens, start, [&](size_t i, int) {
    if (!tokens[i].synthetic()) {
      span.last = i;
    }
    return true;
  });
  span.terminator = std::min(end, tokens.size() - 1);
  span.semicolon =
      tokens[span.terminator].kind == TokenKind::Semicolon && !tokens[span.terminator].synthetic();
  return span;
}

std::string_view tokenText(const SourceText& source, const std::vector<Token>& tokens, size_t first,
                           size_t last) {
  if (last < first) {
    return {};
  }
  return source.slice({tokens[first].range.begin, tokens[last].range.end});
}

std::optional<FixIt> rewriteStatement(const SourceText& source, const std::vector<Token>& tokens,
                                      const CommandTable& commands, size_t start,
                                      std::string_view replacement, std::string title) {
  const StatementSpan span = statementSpan(tokens, start);
  if (tokens[span.terminator].kind == TokenKind::Colon) {
    const TokenKind first = tokens[start].kind;
    std::string checked =
        first == TokenKind::Elif || first == TokenKind::Else ? "if True: pass;\n" : "";
    checked += std::string(replacement) + ": pass;";
    if (!parsesAsRcl(checked, commands)) {
      return std::nullopt;
    }
    return FixIt{std::move(title),
                 {tokens[span.first].range.begin, tokens[span.last].range.end},
                 std::string(replacement)};
  }
  std::string checked(replacement);
  checked += ";";
  if (!parsesAsRcl(checked, commands)) {
    return std::nullopt;
  }
  FixIt fix;
  fix.title = std::move(title);
  fix.range = {tokens[span.first].range.begin, tokens[span.last].range.end};
  fix.newText = span.semicolon ? std::string(replacement) : checked;
  return fix;
}

std::optional<FixIt> editStatement(const SourceText& source, const std::vector<Token>& tokens,
                                   const CommandTable& commands, size_t start, TextRange edited,
                                   std::string_view replacement, std::string title) {
  const StatementSpan span = statementSpan(tokens, start);
  const TextRange whole{tokens[span.first].range.begin, tokens[span.last].range.end};
  if (edited.begin < whole.begin || edited.end > whole.end) {
    return std::nullopt;
  }
  std::string text(source.slice({whole.begin, edited.begin}));
  text += replacement;
  text += source.slice({edited.end, whole.end});
  std::optional<FixIt> fix =
      rewriteStatement(source, tokens, commands, start, text, std::move(title));
  const bool ended = span.semicolon || tokens[span.terminator].kind == TokenKind::Colon;
  if (fix && ended) {
    fix->range = edited; // the statement keeps its end: the one edit is the fix
    fix->newText = std::string(replacement);
  }
  return fix;
}

std::optional<FixIt> removeStatement(const SourceText& source, const std::vector<Token>& tokens,
                                     size_t start, std::string title) {
  const StatementSpan span = statementSpan(tokens, start);
  const bool firstOnLine = start == 0 || endsLine(tokens[start - 1].kind);
  size_t end = span.terminator;
  if (span.semicolon) {
    ++end;
  }
  if (!firstOnLine || end >= tokens.size() || tokens[end].kind != TokenKind::Newline) {
    return std::nullopt;
  }
  const bool aloneInBlock = start > 0 && tokens[start - 1].kind == TokenKind::Indent &&
                            end + 1 < tokens.size() && tokens[end + 1].kind == TokenKind::Dedent;
  FixIt fix;
  fix.title = std::move(title);
  if (aloneInBlock) {
    // The block would be empty: 'pass;' keeps it.
    fix.range = {tokens[start].range.begin, tokens[span.terminator].range.end};
    if (!span.semicolon) {
      fix.range.end = tokens[span.last].range.end;
    }
    fix.newText = "pass;";
    return fix;
  }
  const uint32_t lineStart = source.lineStart(source.lineOf(tokens[start].range.begin));
  const Token& newline = tokens[end];
  fix.range = {lineStart, newline.synthetic() ? source.size() : newline.range.end};
  fix.newText = "";
  return fix;
}

std::optional<BlockSpan> blockAfterHeader(const SourceText& source,
                                          const std::vector<Token>& tokens, size_t header) {
  BlockSpan block;
  // Brackets join their lines, so the header's line ends at the first line-end token.
  size_t i = header;
  while (i < tokens.size() && !endsLine(tokens[i].kind)) {
    ++i;
  }
  if (i == header || i + 1 >= tokens.size() || tokens[i].kind != TokenKind::Newline ||
      tokens[i - 1].kind != TokenKind::Colon || tokens[i + 1].kind != TokenKind::Indent) {
    return std::nullopt;
  }
  block.colon = i - 1;
  block.indent = i + 1;
  int level = 0;
  size_t j = block.indent;
  for (; j < tokens.size() && j - block.indent < kMaxBlockTokens; ++j) {
    if (tokens[j].kind == TokenKind::Indent) {
      ++level;
    } else if (tokens[j].kind == TokenKind::Dedent && --level == 0) {
      break;
    }
  }
  if (j >= tokens.size() || tokens[j].kind != TokenKind::Dedent) {
    return std::nullopt;
  }
  // The block's last line ends with the NEWLINE before the run of DEDENTs that closes it and
  // the blocks nested in it.
  size_t k = j - 1;
  while (k > block.indent && tokens[k].kind == TokenKind::Dedent) {
    --k;
  }
  if (tokens[k].kind != TokenKind::Newline) {
    return std::nullopt;
  }
  block.dedent = j;
  const Token& lastNewline = tokens[k];
  block.headerLine = source.lineStart(source.lineOf(tokens[header].range.begin));
  block.bodyBegin = tokens[i].synthetic() ? source.size() : tokens[i].range.end;
  block.bodyEnd = lastNewline.synthetic() ? source.size() : lastNewline.range.end;
  block.headerIndent = source.slice({block.headerLine, tokens[header].range.begin});
  const std::string_view bodyIndent = source.slice(tokens[block.indent].range);
  if (bodyIndent.size() <= block.headerIndent.size() ||
      bodyIndent.substr(0, block.headerIndent.size()) != block.headerIndent) {
    return std::nullopt; // tabs against spaces: no safe way to take a level off
  }
  block.extraIndent = bodyIndent.substr(block.headerIndent.size());
  return block;
}

FixIt unwrapBlock(const SourceText& source, const BlockSpan& block, std::string title) {
  FixIt fix = dedentLines(source, {block.bodyBegin, block.bodyEnd}, block.headerIndent,
                          block.extraIndent, std::move(title));
  fix.range.begin = block.headerLine; // the header line goes too
  return fix;
}

FixIt dedentLines(const SourceText& source, TextRange lines, std::string_view keepIndent,
                  std::string_view extraIndent, std::string title) {
  const std::string_view body = source.slice(lines);
  std::string out;
  out.reserve(body.size());
  size_t i = 0;
  while (i < body.size()) {
    size_t end = body.find('\n', i);
    end = end == std::string_view::npos ? body.size() : end + 1;
    std::string_view line = body.substr(i, end - i);
    // Keep the header's indentation, drop the block's extra level (blank and comment lines
    // indented less keep what they have).
    const size_t keep = std::min(keepIndent.size(), line.size());
    size_t drop = 0;
    while (drop < extraIndent.size() && keep + drop < line.size() &&
           (line[keep + drop] == ' ' || line[keep + drop] == '\t')) {
      ++drop;
    }
    out.append(line.substr(0, keep));
    out.append(line.substr(keep + drop));
    i = end;
  }
  FixIt fix;
  fix.title = std::move(title);
  fix.range = lines;
  fix.newText = std::move(out);
  return fix;
}

FixIt removeBlock(const BlockSpan& block, std::string title) {
  FixIt fix;
  fix.title = std::move(title);
  fix.range = {block.headerLine, block.bodyEnd};
  fix.newText = "";
  return fix;
}

} // namespace rcl
