#pragma once
// How deep CPython lets the generated module nest. The emitter refuses a program past these,
// and the semantic analysis reports the same programs as errors (M009, M010), so `rclc check`
// never passes a program `rclc compile` refuses. Header-only: sema reads the numbers without
// linking the emitter.

namespace rcl {

/// Deepest RCL block nesting emitted (the module's body is already one indentation level, and
/// split conditions can add one more; CPython allows 99).
inline constexpr int kMaxBlockDepth = 96;
/// Deepest loop nesting emitted (CPython: "too many statically nested blocks" past 20).
inline constexpr int kMaxLoopDepth = 20;

} // namespace rcl
