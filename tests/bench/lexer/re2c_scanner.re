// re2c input: `re2c -W --no-generation-date re2c_scanner.re -o re2c_scanner.cpp` (CMake runs it).
#include "re2c_scanner.h"

namespace rcl::bench {

void re2cScan(const std::string& text, std::vector<Token>& out) {
  using Char = unsigned char;
  const Char* const base = reinterpret_cast<const Char*>(text.data());
  const Char* const limit = base + text.size();
  const Char* YYCURSOR = base;
  const Char* YYMARKER = base;
  const auto emit = [&](TokenKind kind, const Char* start) {
    out.push_back(Token{kind, 0, 0,
                        TextRange{static_cast<uint32_t>(start - base),
                                  static_cast<uint32_t>(YYCURSOR - base)}});
  };
  for (;;) {
    const Char* start = YYCURSOR;
    /*!re2c
      re2c:define:YYCTYPE = Char;
      re2c:yyfill:enable = 0;

      digit  = [0-9];
      letter = [a-zA-Z_];
      ident  = letter (letter | digit)*;
      number = digit+ ("." digit*)? | "." digit+;
      dq     = "\"" ([^"\\\n\x00] | "\\" [^\n\x00])* "\"";
      sq     = "'" ([^'\\\n\x00] | "\\" [^\n\x00])* "'";

      "\x00"          { if (start == limit) { return; } continue; }
      [ \t\f]+        { continue; }
      "\r"? "\n"      { emit(TokenKind::Newline, start); continue; }
      "#" [^\n\x00]*  { continue; }

      "if"            { emit(TokenKind::If, start); continue; }
      "elif"          { emit(TokenKind::Elif, start); continue; }
      "else"          { emit(TokenKind::Else, start); continue; }
      "while"         { emit(TokenKind::While, start); continue; }
      "for"           { emit(TokenKind::For, start); continue; }
      "in"            { emit(TokenKind::In, start); continue; }
      "not"           { emit(TokenKind::Not, start); continue; }
      "and"           { emit(TokenKind::And, start); continue; }
      "or"            { emit(TokenKind::Or, start); continue; }
      "True"          { emit(TokenKind::True, start); continue; }
      "False"         { emit(TokenKind::False, start); continue; }
      "break"         { emit(TokenKind::Break, start); continue; }
      "continue"      { emit(TokenKind::Continue, start); continue; }
      "pass"          { emit(TokenKind::Pass, start); continue; }
      "slam"          { emit(TokenKind::Command0, start); continue; }
      "goto" | "set_end" { emit(TokenKind::Command3, start); continue; }
      "approach" | "forward" | "backward" | "turnleft" | "turnright" | "grasp" | "place"
        | "set_grip" | "say" | "wait" { emit(TokenKind::Command1, start); continue; }
      "get_objects" | "query_user" { emit(TokenKind::Query0, start); continue; }
      "get_position"  { emit(TokenKind::Query1, start); continue; }
      ident           { emit(TokenKind::Identifier, start); continue; }
      number          { emit(TokenKind::Number, start); continue; }
      dq | sq         { emit(TokenKind::String, start); continue; }

      "+"  { emit(TokenKind::Plus, start); continue; }
      "-"  { emit(TokenKind::Minus, start); continue; }
      "*"  { emit(TokenKind::Star, start); continue; }
      "/"  { emit(TokenKind::Slash, start); continue; }
      "%"  { emit(TokenKind::Percent, start); continue; }
      "==" { emit(TokenKind::EqualEqual, start); continue; }
      "!=" { emit(TokenKind::NotEqual, start); continue; }
      "<"  { emit(TokenKind::Less, start); continue; }
      "<=" { emit(TokenKind::LessEqual, start); continue; }
      ">"  { emit(TokenKind::Greater, start); continue; }
      ">=" { emit(TokenKind::GreaterEqual, start); continue; }
      "="  { emit(TokenKind::Assign, start); continue; }
      "("  { emit(TokenKind::LParen, start); continue; }
      ")"  { emit(TokenKind::RParen, start); continue; }
      "["  { emit(TokenKind::LBracket, start); continue; }
      "]"  { emit(TokenKind::RBracket, start); continue; }
      ","  { emit(TokenKind::Comma, start); continue; }
      ":"  { emit(TokenKind::Colon, start); continue; }
      ";"  { emit(TokenKind::Semicolon, start); continue; }
      *    { continue; }
    */
  }
}

} // namespace rcl::bench
