// Parsing, printing, typing and evaluation of program expressions.
#include "bcse/framework/expr.hpp"

#include "bcse/value.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace bcse {

namespace {

struct Token {
  enum class Kind { Name, Int, Double, Sym, End, Bad } kind = Kind::End;
  std::string text;
  std::size_t pos = 0;
};

bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::vector<Token> lex(const std::string& s) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
      continue;
    }
    Token t;
    t.pos = i;
    if (is_name_start(c)) {
      std::size_t j = i;
      while (j < s.size() && is_name_char(s[j])) ++j;
      t.kind = Token::Kind::Name;
      t.text = s.substr(i, j - i);
      i = j;
    } else if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      std::size_t j = i;
      bool real = false;
      while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
      if (j < s.size() && s[j] == '.') {
        real = true;
        ++j;
        while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
      }
      if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
        std::size_t k = j + 1;
        if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
        if (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) {
          real = true;
          j = k;
          while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
        }
      }
      t.kind = real ? Token::Kind::Double : Token::Kind::Int;
      t.text = s.substr(i, j - i);
      if (j < s.size() && is_name_char(s[j])) {  // "3x"
        while (j < s.size() && is_name_char(s[j])) ++j;
        t.kind = Token::Kind::Bad;
        t.text = s.substr(i, j - i);
      }
      i = j;
    } else {
      static const char* two[] = {"==", "!=", "<=", ">="};
      t.kind = Token::Kind::Sym;
      for (const char* op : two)
        if (s.compare(i, 2, op) == 0) t.text = op;
      if (t.text.empty()) {
        if (std::string("()<>+-,").find(c) != std::string::npos) {
          t.text = std::string(1, c);
        } else {
          t.kind = Token::Kind::Bad;
          t.text = std::string(1, c);
        }
      }
      i += t.text.size();
    }
    out.push_back(t);
  }
  Token end;
  end.pos = s.size();
  out.push_back(end);
  return out;
}

bool is_keyword(const std::string& w) {
  return w == "and" || w == "or" || w == "not" || w == "true" || w == "false";
}

class Parser {
 public:
  Parser(const std::string& text, const Loc& start, Diagnostics& d) : text_(text), start_(start), d_(d), toks_(lex(text)) {}

  ExprPtr parse() {
    for (const auto& t : toks_)
      if (t.kind == Token::Kind::Bad) return fail(t, "unexpected '" + t.text + "' in expression '" + text_ + "'");
    if (toks_.size() == 1) return fail(toks_[0], "empty expression");
    ExprPtr e = parse_or();
    if (e && peek().kind != Token::Kind::End)
      return fail(peek(), "unexpected '" + peek().text + "' in expression '" + text_ + "'" +
                              (peek().kind == Token::Kind::Sym && is_cmp(peek().text)
                                   ? "; comparisons do not chain, write 'a < b and b < c'"
                                   : ""));
    return e;
  }

 private:
  static bool is_cmp(const std::string& s) {
    return s == "==" || s == "!=" || s == "<" || s == "<=" || s == ">" || s == ">=";
  }
  const Token& peek() const { return toks_[k_]; }
  bool at_sym(const char* s) const { return peek().kind == Token::Kind::Sym && peek().text == s; }
  bool at_word(const char* w) const { return peek().kind == Token::Kind::Name && peek().text == w; }
  Loc loc_of(const Token& t) const { return {start_.file, start_.line, start_.column + static_cast<int>(t.pos)}; }
  ExprPtr fail(const Token& t, const std::string& msg) {
    if (!failed_) d_.error(loc_of(t), msg);
    failed_ = true;
    return nullptr;
  }
  std::shared_ptr<Expr> node(Expr::Op op, const Token& t) {
    auto e = std::make_shared<Expr>();
    e->op = op;
    e->loc = loc_of(t);
    return e;
  }
  ExprPtr binary(Expr::Op op, const Token& t, ExprPtr a, ExprPtr b) {
    if (!a || !b) return nullptr;
    auto e = node(op, t);
    e->loc = a->loc;
    e->args = {std::move(a), std::move(b)};
    return e;
  }
  struct Depth {
    Parser& p;
    explicit Depth(Parser& q) : p(q) { ++p.depth_; }
    ~Depth() { --p.depth_; }
  };

  ExprPtr parse_or() {
    ExprPtr a = parse_and();
    while (a && at_word("or")) {
      const Token t = toks_[k_++];
      a = binary(Expr::Op::Or, t, a, parse_and());
    }
    return a;
  }
  ExprPtr parse_and() {
    ExprPtr a = parse_not();
    while (a && at_word("and")) {
      const Token t = toks_[k_++];
      a = binary(Expr::Op::And, t, a, parse_not());
    }
    return a;
  }
  ExprPtr parse_not() {
    Depth guard(*this);
    if (depth_ > 64) return fail(peek(), "expression nests too deeply");
    if (at_word("not")) {
      const Token t = toks_[k_++];
      ExprPtr x = parse_not();
      if (!x) return nullptr;
      auto e = node(Expr::Op::Not, t);
      e->args = {x};
      return e;
    }
    return parse_cmp();
  }
  ExprPtr parse_cmp() {
    ExprPtr a = parse_sum();
    if (!a || peek().kind != Token::Kind::Sym || !is_cmp(peek().text)) return a;
    const Token t = toks_[k_++];
    static const std::pair<const char*, Expr::Op> ops[] = {{"==", Expr::Op::Eq}, {"!=", Expr::Op::Ne}, {"<", Expr::Op::Lt},
                                                          {"<=", Expr::Op::Le}, {">", Expr::Op::Gt}, {">=", Expr::Op::Ge}};
    Expr::Op op = Expr::Op::Eq;
    for (const auto& [s, o] : ops)
      if (t.text == s) op = o;
    return binary(op, t, a, parse_sum());
  }
  ExprPtr parse_sum() {
    ExprPtr a = parse_unary();
    while (a && (at_sym("+") || at_sym("-"))) {
      const Token t = toks_[k_++];
      a = binary(t.text == "+" ? Expr::Op::Add : Expr::Op::Sub, t, a, parse_unary());
    }
    return a;
  }
  ExprPtr parse_unary() {
    Depth guard(*this);
    if (depth_ > 64) return fail(peek(), "expression nests too deeply");
    if (at_sym("-")) {
      const Token t = toks_[k_++];
      ExprPtr x = parse_unary();
      if (!x) return nullptr;
      auto e = node(Expr::Op::Neg, t);
      e->args = {x};
      return e;
    }
    return parse_atom();
  }
  ExprPtr parse_atom() {
    const Token t = peek();
    switch (t.kind) {
      case Token::Kind::Int: {
        ++k_;
        auto e = node(Expr::Op::Int, t);
        auto r = std::from_chars(t.text.data(), t.text.data() + t.text.size(), e->i);
        if (r.ec != std::errc()) return fail(t, "integer '" + t.text + "' is too large");
        return e;
      }
      case Token::Kind::Double: {
        ++k_;
        auto e = node(Expr::Op::Double, t);
        auto r = std::from_chars(t.text.data(), t.text.data() + t.text.size(), e->d);
        if (r.ec != std::errc() || !std::isfinite(e->d)) return fail(t, "number '" + t.text + "' is out of range");
        return e;
      }
      case Token::Kind::Name: {
        ++k_;
        if (t.text == "true" || t.text == "false") {
          auto e = node(Expr::Op::Bool, t);
          e->b = t.text == "true";
          return e;
        }
        if (is_keyword(t.text)) return fail(t, "expected a value after '" + t.text + "'");
        if ((t.text == "len" || t.text == "range") && at_sym("(")) return call(t);
        auto e = node(Expr::Op::Name, t);
        e->name = t.text;
        return e;
      }
      case Token::Kind::Sym:
        if (t.text == "(") {
          ++k_;
          Depth guard(*this);
          if (depth_ > 64) return fail(t, "expression nests too deeply");
          ExprPtr e = parse_or();
          if (!e) return nullptr;
          if (!at_sym(")")) return fail(peek(), "expected ')' to close the '(' at column " + std::to_string(loc_of(t).column));
          ++k_;
          return e;
        }
        return fail(t, "expected a value, got '" + t.text + "'");
      case Token::Kind::End: return fail(t, "expression '" + text_ + "' ends early, expected a value");
      case Token::Kind::Bad: break;
    }
    return fail(t, "unexpected '" + t.text + "'");
  }
  ExprPtr call(const Token& fn) {
    ++k_;  // '('
    if (fn.text == "len") {
      const Token a = peek();
      if (a.kind != Token::Kind::Name || is_keyword(a.text)) return fail(a, "len() takes the name of a list value");
      ++k_;
      if (!at_sym(")")) return fail(peek(), "expected ')' after len(" + a.text);
      ++k_;
      auto e = node(Expr::Op::Len, fn);
      e->name = a.text;
      return e;
    }
    auto e = node(Expr::Op::Range, fn);
    while (true) {
      ExprPtr x = parse_or();
      if (!x) return nullptr;
      e->args.push_back(x);
      if (at_sym(",")) {
        ++k_;
        continue;
      }
      if (at_sym(")")) break;
      return fail(peek(), "expected ',' or ')' in range(...)");
    }
    ++k_;
    if (e->args.size() > 3) return fail(fn, "range() takes 1 to 3 numbers: range(stop), range(start, stop) or range(start, stop, step)");
    return e;
  }

  const std::string& text_;
  Loc start_;
  Diagnostics& d_;
  std::vector<Token> toks_;
  std::size_t k_ = 0;
  int depth_ = 0;
  bool failed_ = false;
};

int prec(Expr::Op op) {
  switch (op) {
    case Expr::Op::Or: return 1;
    case Expr::Op::And: return 2;
    case Expr::Op::Not: return 3;
    case Expr::Op::Eq: case Expr::Op::Ne: case Expr::Op::Lt: case Expr::Op::Le: case Expr::Op::Gt: case Expr::Op::Ge: return 4;
    case Expr::Op::Add: case Expr::Op::Sub: return 5;
    case Expr::Op::Neg: return 6;
    default: return 7;
  }
}

const char* sym(Expr::Op op) {
  switch (op) {
    case Expr::Op::Or: return "or";
    case Expr::Op::And: return "and";
    case Expr::Op::Eq: return "==";
    case Expr::Op::Ne: return "!=";
    case Expr::Op::Lt: return "<";
    case Expr::Op::Le: return "<=";
    case Expr::Op::Gt: return ">";
    case Expr::Op::Ge: return ">=";
    case Expr::Op::Add: return "+";
    case Expr::Op::Sub: return "-";
    default: return "?";
  }
}

std::string fmt_double(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string print(const Expr& e, int min_prec) {
  std::string s;
  const int p = prec(e.op);
  switch (e.op) {
    case Expr::Op::Bool: s = e.b ? "true" : "false"; break;
    case Expr::Op::Int: s = std::to_string(e.i); break;
    case Expr::Op::Double: s = fmt_double(e.d); break;
    case Expr::Op::Name: s = e.name; break;
    case Expr::Op::Len: s = "len(" + e.name + ")"; break;
    case Expr::Op::Range:
      s = "range(";
      for (std::size_t k = 0; k < e.args.size(); ++k) s += (k ? ", " : "") + print(*e.args[k], 0);
      s += ")";
      break;
    case Expr::Op::Not: s = "not " + print(*e.args[0], p); break;
    case Expr::Op::Neg: s = "-" + print(*e.args[0], p); break;
    default: {
      const bool cmp = p == 4;
      s = print(*e.args[0], cmp ? p + 1 : p) + " " + sym(e.op) + " " + print(*e.args[1], p + 1);
    }
  }
  return p < min_prec ? "(" + s + ")" : s;
}

bool numeric(const std::string& t) { return t == "int" || t == "double"; }

}  // namespace

ExprPtr parse_expr(const std::string& text, const Loc& start, Diagnostics& d) { return Parser(text, start, d).parse(); }

std::string to_string(const Expr& e) { return print(e, 0); }

void names_read(const Expr& e, std::vector<const Expr*>& out) {
  if (e.op == Expr::Op::Name || e.op == Expr::Op::Len) out.push_back(&e);
  for (const auto& a : e.args) names_read(*a, out);
}

std::string type_of(const Expr& e, const TypeOf& types, Diagnostics* d) {
  auto quoted = [](const Expr& x) { return "'" + to_string(x) + "'"; };
  auto err = [&](const Expr& at, const std::string& msg) {
    if (d) d->error(at.loc, msg);
    return std::string();
  };
  switch (e.op) {
    case Expr::Op::Bool: return "bool";
    case Expr::Op::Int: return "int";
    case Expr::Op::Double: return "double";
    case Expr::Op::Name: return types(e.name);
    case Expr::Op::Len: {
      const std::string t = types(e.name);
      if (t.empty()) return "";
      if (list_element_type(t).empty()) {
        std::string all;
        for (const auto& l : list_types()) all += (all.empty() ? "" : ", ") + l;
        return err(e, "len() needs a list value, but '" + e.name + "' is " + t + " (lists: " + all + ")");
      }
      return "int";
    }
    case Expr::Op::Range: return err(e, "range(...) may only follow 'in:' of a 'for' step");
    case Expr::Op::Not: case Expr::Op::And: case Expr::Op::Or: {
      bool ok = true;
      for (const auto& a : e.args) {
        const std::string t = type_of(*a, types, d);
        if (t.empty()) ok = false;
        else if (t != "bool") {
          ok = false;
          err(*a, e.op == Expr::Op::Not ? "'not' needs a bool, but " + quoted(*a) + " is " + t
                                        : std::string("'") + sym(e.op) + "' needs bool operands, but " + quoted(*a) + " is " + t);
        }
      }
      return ok ? "bool" : "";
    }
    case Expr::Op::Neg: {
      const std::string t = type_of(*e.args[0], types, d);
      if (t.empty()) return "";
      if (!numeric(t)) return err(*e.args[0], "'-' needs an int or double, but " + quoted(*e.args[0]) + " is " + t);
      return t;
    }
    default: break;
  }
  const std::string a = type_of(*e.args[0], types, d), b = type_of(*e.args[1], types, d);
  if (a.empty() || b.empty()) return "";
  const bool arith = e.op == Expr::Op::Add || e.op == Expr::Op::Sub;
  const bool equality = e.op == Expr::Op::Eq || e.op == Expr::Op::Ne;
  if (numeric(a) && numeric(b)) return arith ? (a == "int" && b == "int" ? "int" : "double") : "bool";
  if (equality && a == "bool" && b == "bool") return "bool";
  const std::string what = arith ? std::string("'") + sym(e.op) + "' takes int or double values"
                           : equality ? std::string("'") + sym(e.op) + "' compares two numbers or two bools"
                                      : std::string("'") + sym(e.op) + "' compares int or double values";
  return err(e, "type error in " + quoted(e) + ": " + what + ", but " + quoted(*e.args[0]) + " is " + a + " and " +
                    quoted(*e.args[1]) + " is " + b);
}

Value Scalar::to_value() const {
  switch (type) {
    case Type::Bool: return Value::make(b);
    case Type::Int: return Value::make(i);
    case Type::Double: return Value::make(d);
  }
  return {};
}

namespace {
double as_double(const Scalar& s) { return s.type == Scalar::Type::Int ? static_cast<double>(s.i) : s.d; }
Scalar of_bool(bool v) {
  Scalar s;
  s.b = v;
  return s;
}
}  // namespace

Scalar eval(const Expr& e, const std::function<const Value*(const std::string&)>& lookup) {
  auto get = [&](const std::string& n) -> const Value& {
    const Value* v = lookup(n);
    if (!v) throw std::runtime_error("expression reads value '" + n + "', which was never written");
    return *v;
  };
  Scalar r;
  switch (e.op) {
    case Expr::Op::Bool: return of_bool(e.b);
    case Expr::Op::Int: r.type = Scalar::Type::Int; r.i = e.i; return r;
    case Expr::Op::Double: r.type = Scalar::Type::Double; r.d = e.d; return r;
    case Expr::Op::Name: {
      const Value& v = get(e.name);
      if (v.type() == "bool") return of_bool(v.as<bool>());
      if (v.type() == "int") { r.type = Scalar::Type::Int; r.i = v.as<std::int64_t>(); return r; }
      if (v.type() == "double") { r.type = Scalar::Type::Double; r.d = v.as<double>(); return r; }
      throw std::runtime_error("value '" + e.name + "' is " + v.type() + ", not a bool or number");
    }
    case Expr::Op::Len:
      r.type = Scalar::Type::Int;
      r.i = static_cast<std::int64_t>(list_size(get(e.name)));
      return r;
    case Expr::Op::Range: throw std::runtime_error("range(...) outside a 'for'");
    case Expr::Op::Not: return of_bool(!eval(*e.args[0], lookup).b);
    case Expr::Op::And: return of_bool(eval(*e.args[0], lookup).b && eval(*e.args[1], lookup).b);
    case Expr::Op::Or: return of_bool(eval(*e.args[0], lookup).b || eval(*e.args[1], lookup).b);
    case Expr::Op::Neg: {
      r = eval(*e.args[0], lookup);
      if (r.type == Scalar::Type::Int) {
        if (__builtin_sub_overflow(std::int64_t{0}, r.i, &r.i)) throw std::runtime_error("integer overflow in '" + to_string(e) + "'");
      } else {
        r.d = -r.d;
      }
      return r;
    }
    default: break;
  }
  const Scalar a = eval(*e.args[0], lookup), b = eval(*e.args[1], lookup);
  if (e.op == Expr::Op::Add || e.op == Expr::Op::Sub) {
    if (a.type == Scalar::Type::Int && b.type == Scalar::Type::Int) {
      r.type = Scalar::Type::Int;
      const bool over = e.op == Expr::Op::Add ? __builtin_add_overflow(a.i, b.i, &r.i) : __builtin_sub_overflow(a.i, b.i, &r.i);
      if (over) throw std::runtime_error("integer overflow in '" + to_string(e) + "'");
      return r;
    }
    r.type = Scalar::Type::Double;
    r.d = e.op == Expr::Op::Add ? as_double(a) + as_double(b) : as_double(a) - as_double(b);
    return r;
  }
  if (a.type == Scalar::Type::Bool) return of_bool(e.op == Expr::Op::Eq ? a.b == b.b : a.b != b.b);
  // Two ints compare exactly; otherwise as doubles.
  const bool ints = a.type == Scalar::Type::Int && b.type == Scalar::Type::Int;
  auto cmp = [&](auto x, auto y) {
    switch (e.op) {
      case Expr::Op::Eq: return x == y;
      case Expr::Op::Ne: return x != y;
      case Expr::Op::Lt: return x < y;
      case Expr::Op::Le: return x <= y;
      case Expr::Op::Gt: return x > y;
      default: return x >= y;
    }
  };
  return of_bool(ints ? cmp(a.i, b.i) : cmp(as_double(a), as_double(b)));
}

}  // namespace bcse
