#pragma once
// ASCII case folding for protocol text (HTTP-style header names, transcript markers), where
// the locale must not matter: std::tolower depends on it and takes an int.

namespace rcl {

constexpr char lowerAscii(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

} // namespace rcl
