// Located error messages: every load-time problem carries file:line:column.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace bcse {

struct Loc {
  std::string file;
  int line = 0;    ///< 1-based; 0 when unknown
  int column = 0;  ///< 1-based
  std::string str() const;
};

struct Diagnostic {
  Loc loc;
  std::string message;
  std::string str() const;  ///< "file:line:col: error: message"
};

class Diagnostics {
 public:
  void error(Loc loc, std::string message) { items_.push_back({std::move(loc), std::move(message)}); }
  bool empty() const { return items_.empty(); }
  size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  void append(const Diagnostics& o) { items_.insert(items_.end(), o.items_.begin(), o.items_.end()); }
  std::string str() const;  ///< one line each, in order of position
 private:
  std::vector<Diagnostic> items_;
};

/// Thrown with every problem found, never just the first.
class LoadError : public std::runtime_error {
 public:
  explicit LoadError(Diagnostics d) : std::runtime_error(d.str()), diags_(std::move(d)) {}
  const Diagnostics& diagnostics() const { return diags_; }
 private:
  Diagnostics diags_;
};

/// Up to `max` candidates nearest to `word` by edit distance (close ones only).
std::vector<std::string> nearest(const std::string& word, const std::vector<std::string>& candidates, size_t max = 3);
/// " (did you mean 'a' or 'b'?)" or "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace bcse
