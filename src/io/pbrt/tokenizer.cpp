#include "io/pbrt/tokenizer.h"

namespace ruleta::io {

namespace {
// (Appending avoids g++ 12's false -Wrestrict on "literal" + std::string&&.)
std::string quoted(char q, const std::string& text) {
  std::string s(1, q);
  s += quote_for_message(text);
  s += q;
  return s;
}
}  // namespace

std::string Token::describe() const {
  switch (kind) {
    case TokenKind::End:
      return "end of file";
    case TokenKind::LeftBracket:
      return "'['";
    case TokenKind::RightBracket:
      return "']'";
    case TokenKind::String:
      return quoted('"', text);
    case TokenKind::Word:
      break;
  }
  return quoted('\'', text);
}

Tokenizer::Tokenizer(std::string text, std::string file)
    : text_(std::move(text)), file_(std::make_shared<const std::string>(std::move(file))) {
  const auto b = [&](std::size_t i) { return static_cast<unsigned char>(text_[i]); };
  if (text_.size() >= 2 && ((b(0) == 0xfe && b(1) == 0xff) || (b(0) == 0xff && b(1) == 0xfe)))
    throw ParseError(here(), "file is UTF-16 encoded; pbrt scene files are ASCII or UTF-8");
  if (text_.size() >= 3 && b(0) == 0xef && b(1) == 0xbb && b(2) == 0xbf) pos_ = 3;  // UTF-8 BOM
}

SourceLocation Tokenizer::here() const { return SourceLocation{file_, line_, column_}; }

int Tokenizer::get() {
  if (pos_ >= text_.size()) return -1;
  const int c = static_cast<unsigned char>(text_[pos_++]);
  if (c == '\n') {
    ++line_;
    column_ = 1;
  } else {
    ++column_;
  }
  return c;
}

const Token& Tokenizer::peek() {
  if (!peeked_) peeked_ = scan();
  return *peeked_;
}

Token Tokenizer::next() {
  if (peeked_) {
    Token t = std::move(*peeked_);
    peeked_.reset();
    return t;
  }
  return scan();
}

Token Tokenizer::scan() {
  const auto is_space = [](int c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (true) {
    Token t;
    t.loc = here();
    const int c = get();
    if (c < 0) {
      t.kind = TokenKind::End;
      return t;
    }
    if (is_space(c)) continue;
    if (c == '#') {  // comment to end of line
      while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') get();
      continue;
    }
    if (c == '[' || c == ']') {
      t.kind = c == '[' ? TokenKind::LeftBracket : TokenKind::RightBracket;
      t.text = std::string(1, static_cast<char>(c));
      return t;
    }
    if (c == '"') {
      t.kind = TokenKind::String;
      while (true) {
        const SourceLocation at = here();
        const int d = get();
        if (d < 0)
          throw ParseError(t.loc, "unterminated string: end of file before the closing '\"'");
        if (d == '\n' || d == '\r')
          throw ParseError(t.loc, "unterminated string: end of line before the closing '\"'");
        if (d == '"') break;
        if (d != '\\') {
          t.text += static_cast<char>(d);
          continue;
        }
        const int e = get();
        switch (e) {
          case 'b':
            t.text += '\b';
            break;
          case 'f':
            t.text += '\f';
            break;
          case 'n':
            t.text += '\n';
            break;
          case 'r':
            t.text += '\r';
            break;
          case 't':
            t.text += '\t';
            break;
          case '\\':
            t.text += '\\';
            break;
          case '\'':
            t.text += '\'';
            break;
          case '"':
            t.text += '"';
            break;
          case -1:
            throw ParseError(t.loc, "unterminated string: end of file after '\\'");
          default:
            throw ParseError(at, "unknown escape sequence '\\" +
                                     quote_for_message(std::string(1, static_cast<char>(e))) +
                                     "' in string");
        }
      }
      return t;
    }
    t.kind = TokenKind::Word;
    t.text = std::string(1, static_cast<char>(c));
    while (pos_ < text_.size()) {
      const int d = static_cast<unsigned char>(text_[pos_]);
      if (is_space(d) || d == '"' || d == '[' || d == ']') break;
      t.text += static_cast<char>(get());
    }
    return t;
  }
}

}  // namespace ruleta::io
