#include "analysis/folding.h"

#include "lexer/comments.h"

#include <algorithm>

namespace rcl::lsp {

namespace {

bool opensBlock(TokenKind kind) {
  return kind == TokenKind::If || kind == TokenKind::Elif || kind == TokenKind::Else ||
         kind == TokenKind::While || kind == TokenKind::For;
}

void addBlocks(const Compilation& compilation, std::vector<FoldingRange>& out) {
  const SourceText& source = compilation.source();
  struct Open {
    bool header;        // opened by a header, not an unexpected indent
    uint32_t startLine; // the header's first line
  };
  std::vector<Open> open;
  const Token* lineFirst = nullptr; // first token of the current logical line
  const Token* lastReal = nullptr;  // last token written in the text
  bool lineDone = true;
  for (const Token& token : compilation.parse().tokens) {
    switch (token.kind) {
    case TokenKind::Newline:
      lineDone = true;
      break;
    case TokenKind::Indent:
      open.push_back({lineFirst && opensBlock(lineFirst->kind),
                      lineFirst ? source.lineOf(lineFirst->range.begin) : 0});
      break;
    case TokenKind::Dedent:
      if (!open.empty()) {
        const Open block = open.back();
        open.pop_back();
        const uint32_t endLine = lastReal ? source.lineOf(lastReal->range.end) : 0;
        if (block.header && endLine > block.startLine) {
          out.push_back({block.startLine, endLine, FoldingKind::Region});
        }
      }
      break;
    default:
      if (!isLayout(token.kind) && !token.synthetic()) {
        if (lineDone) {
          lineFirst = &token;
          lineDone = false;
        }
        lastReal = &token;
      }
      break;
    }
  }
}

void addCommentRuns(const Compilation& compilation, std::vector<FoldingRange>& out) {
  const SourceText& source = compilation.source();
  bool inRun = false;
  uint32_t start = 0;
  uint32_t last = 0;
  const auto close = [&] {
    if (inRun && last > start) {
      out.push_back({start, last, FoldingKind::Comment});
    }
  };
  for (const Comment& comment : findComments(source, compilation.parse().tokens)) {
    if (comment.trailing) {
      continue;
    }
    const uint32_t line = source.lineOf(comment.range.begin);
    if (inRun && line == last + 1) {
      last = line;
      continue;
    }
    close();
    inRun = true;
    start = last = line;
  }
  close();
}

} // namespace

std::vector<FoldingRange> foldingRanges(const Compilation& compilation) {
  std::vector<FoldingRange> out;
  addBlocks(compilation, out);
  addCommentRuns(compilation, out);
  std::ranges::stable_sort(out, {}, &FoldingRange::startLine);
  return out;
}

} // namespace rcl::lsp
