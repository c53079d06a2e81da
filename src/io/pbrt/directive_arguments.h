// Reading a directive's arguments from the token stream: quoted strings, numbers, the 16
// numbers of a matrix, and parameter lists `"type name" [ values ] …` (pbrt.org/fileformat-v4,
// "Parameter lists"). Every function takes the directive's token for its messages; every error
// is a ParseError at the offending token (or at the declaration, for a list of the wrong
// length for its type).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/matrix4.h"
#include "io/pbrt/param_set.h"
#include "io/pbrt/tokenizer.h"

namespace ruleta::io {

// The next token, which must exist (not the end of the file): the directive needs `what`.
Token take_token(Tokenizer& in, const std::string& what, const Token& directive);
// A quoted string.
std::string take_string(Tokenizer& in, const std::string& what, const Token& directive);
// A finite number (pbrt accepts no "inf" or "nan"); n of them.
double take_number(Tokenizer& in, const Token& directive, const char* what);
std::vector<double> take_numbers(Tokenizer& in, const Token& directive, int n);
// `[ 16 numbers ]` (Transform, ConcatTransform), in pbrt's column-major order.
Matrix4 take_matrix(Tokenizer& in, const Token& directive);
// The parameter list that follows: ends at the first token that is not a quoted string.
// `search_dir` is where the list's file names resolve (ParamSet::get_filename); a pbrt-v3 type
// spelling ("point", "color") is read as pbrt-v4's with a note.
ParamSet take_params(Tokenizer& in, const std::shared_ptr<const std::string>& search_dir,
                     const Diagnostics& diag);
}  // namespace ruleta::io
