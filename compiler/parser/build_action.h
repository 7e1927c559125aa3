#pragma once
// The syntax-tree actions a grammar alternative can name with `-> Action`.
//
// When the parser expands an alternative with an action, it marks the value stack; when the
// alternative is complete it hands everything matched since the mark (tokens and nodes) to the
// action, which builds one node (parser/tree_builder.cpp). The grammar tool rejects an action
// name not listed here.

#include <cstdint>

namespace rcl {

#define RCL_BUILD_ACTIONS(X)                                                                       \
  X(None)                                                                                          \
  X(Program)                                                                                       \
  X(Block)                                                                                         \
  X(UnexpectedIndent)                                                                              \
  X(Assign)                                                                                        \
  X(Break)                                                                                         \
  X(Continue)                                                                                      \
  X(Pass)                                                                                          \
  X(Command)                                                                                       \
  X(If)                                                                                            \
  X(While)                                                                                         \
  X(For)                                                                                           \
  X(BoolChain)                                                                                     \
  X(Unary)                                                                                         \
  X(Compare)                                                                                       \
  X(BinaryChain)                                                                                   \
  X(Postfix)                                                                                       \
  X(Number)                                                                                        \
  X(String)                                                                                        \
  X(Bool)                                                                                          \
  X(Name)                                                                                          \
  X(Paren)                                                                                         \
  X(List)                                                                                          \
  X(Query)

enum class BuildAction : uint8_t {
#define RCL_X(name) name,
  RCL_BUILD_ACTIONS(RCL_X)
#undef RCL_X
};

} // namespace rcl
