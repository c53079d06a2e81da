// Tokenizer for the pbrt-v4 scene format (pbrt.org/fileformat-v4).
//
// The format is free-form: tokens are separated by white space; `#` starts a comment that runs
// to the end of the line; `[` and `]` are tokens of their own; a string is enclosed in double
// quotes, may not span lines, and knows the escapes \b \f \n \r \t \\ \' \". Everything else
// is a bare word (a directive name, a number, true/false), ending at white space, a quote or
// a bracket. A comment begins only where a token could begin.
//
// Every token carries its location (file, line, column of its first byte). Errors
// (unterminated string, bad escape, UTF-16 input) throw ParseError at the string's opening
// quote or the offending byte. The tokenizer always advances, so no input makes it loop.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "io/pbrt/diagnostics.h"

namespace ruleta::io {

enum class TokenKind { Word, String, LeftBracket, RightBracket, End };

struct Token {
  TokenKind kind = TokenKind::End;
  std::string text;  // a word as written; a string without its quotes, escapes decoded
  SourceLocation loc;

  bool is_word(const char* w) const { return kind == TokenKind::Word && text == w; }
  // How the token reads in a message: "end of file", "'['", "\"a string\"", "'word'".
  std::string describe() const;
};

class Tokenizer {
 public:
  // `file` names the text in locations (a path, or a virtual name like "<string>").
  Tokenizer(std::string text, std::string file);

  Token next();         // the next token; TokenKind::End forever at the end
  const Token& peek();  // the token next() will return
  const std::shared_ptr<const std::string>& file() const { return file_; }
  SourceLocation here() const;  // the current position (end of input once exhausted)

 private:
  Token scan();
  int get();  // next byte or -1, tracking line and column

  std::string text_;
  std::shared_ptr<const std::string> file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
  std::optional<Token> peeked_;
};

}  // namespace ruleta::io
