#include "lexer/token.h"

namespace rcl {

std::string_view grammarName(TokenKind kind) {
  switch (kind) {
#define RCL_X(k, grammarName, display)                                                             \
  case TokenKind::k:                                                                               \
    return grammarName;
    RCL_TOKEN_KINDS(RCL_X)
#undef RCL_X
  case TokenKind::Count:
    break;
  }
  return "?";
}

std::string_view displayName(TokenKind kind) {
  switch (kind) {
#define RCL_X(k, grammarName, display)                                                             \
  case TokenKind::k:                                                                               \
    return display;
    RCL_TOKEN_KINDS(RCL_X)
#undef RCL_X
  case TokenKind::Count:
    break;
  }
  return "?";
}

} // namespace rcl
