// Expressions of the program language: conditions (`if`, `until`,
// `result.success`), `set:` assignments and `for ... in: range(...)`.
//
//   expr := or;  or := and {'or' and};  and := not {'and' not};  not := 'not' not | cmp
//   cmp  := sum [('=='|'!='|'<'|'<='|'>'|'>=') sum]   (comparisons do not chain)
//   sum  := unary {('+'|'-') unary};  unary := '-' unary | atom
//   atom := INT | DOUBLE | 'true' | 'false' | NAME | 'len(' NAME ')' | 'range(' expr {',' expr} ')' | '(' expr ')'
//
// Values are bool, int or double; int op int stays int, int with double is double.
#pragma once

#include "bcse/framework/diagnostics.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace bcse {

class Value;

struct Expr {
  enum class Op { Bool, Int, Double, Name, Len, Range, Not, Neg, And, Or, Eq, Ne, Lt, Le, Gt, Ge, Add, Sub };
  Op op = Op::Bool;
  bool b = false;
  std::int64_t i = 0;
  double d = 0;
  std::string name;  ///< Name, Len
  std::vector<std::shared_ptr<const Expr>> args;
  Loc loc;  ///< of the token that starts it
};
using ExprPtr = std::shared_ptr<const Expr>;

/// Parses `text` written at `start` (the column of its first character).
/// Reports every problem into `d` and returns nullptr on any.
ExprPtr parse_expr(const std::string& text, const Loc& start, Diagnostics& d);

/// Canonical text: parses back to the same expression.
std::string to_string(const Expr& e);

/// Every value name the expression reads, in order of appearance.
void names_read(const Expr& e, std::vector<const Expr*>& out);

/// Type of a value name, or "" when it has none (yet).
using TypeOf = std::function<std::string(const std::string&)>;

/// The expression's type ("bool", "int", "double"), or "" when an operand's
/// type is unknown or wrong. With `d`, each wrong type is reported at its place.
std::string type_of(const Expr& e, const TypeOf& types, Diagnostics* d);

/// A scalar result of evaluation.
struct Scalar {
  enum class Type { Bool, Int, Double } type = Type::Bool;
  bool b = false;
  std::int64_t i = 0;
  double d = 0;
  Value to_value() const;
};

/// Evaluates a validated expression. Throws std::runtime_error on a missing
/// value or an integer overflow.
Scalar eval(const Expr& e, const std::function<const Value*(const std::string&)>& lookup);

/// Lists the program can iterate and measure: element type of a list type
/// ("" if the type is not a list), its length and its elements.
std::string list_element_type(const std::string& list_type);
std::size_t list_size(const Value& list);
Value list_element(const Value& list, std::size_t index);
/// The list types, for messages.
std::vector<std::string> list_types();

}  // namespace bcse
