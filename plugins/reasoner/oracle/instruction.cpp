#include "instruction.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>
#include <vector>

namespace bcse::oracle {

namespace {

using Words = std::vector<std::string>;

Words split(const std::string& text) {
  std::string s;
  for (char c : text) s += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : ' ';
  std::istringstream in(s);
  Words w;
  for (std::string t; in >> t;) w.push_back(t);
  return w;
}

bool has(const Words& w, const std::string& t) { return std::find(w.begin(), w.end(), t) != w.end(); }
bool has_any(const Words& w, std::initializer_list<const char*> ts) {
  for (const char* t : ts)
    if (has(w, t)) return true;
  return false;
}

const std::set<std::string>& filler() {
  static const std::set<std::string> s{"pick", "up", "grab", "grasp", "get", "take", "fetch", "me", "please", "the", "a",
                                       "an", "of", "by", "its", "it", "one", "that", "which", "who", "was", "were", "is",
                                       "has", "been", "got", "to", "from", "on", "onto", "in", "into", "across", "over",
                                       "with", "something", "table", "and", "then"};
  return s;
}
const std::set<std::string>& generic() {
  static const std::set<std::string> s{"object", "thing", "item"};
  return s;
}
int ordinal(const Words& w) {
  static const std::pair<const char*, int> words[] = {{"first", 0}, {"earliest", 0}, {"second", 1}, {"third", 2},
                                                      {"fourth", 3}, {"fifth", 4},    {"last", -1},  {"latest", -1},
                                                      {"final", -1}};
  for (const auto& [t, k] : words)
    if (has(w, t)) return k;
  return -2;  // none given
}
bool is_ordinal(const std::string& t) { return ordinal({t}) != -2; }

// Which events a clause speaks of, and whether the referred object is the event's object or its
// other (the ball "that was covered" is the cover event's other).
struct Clause {
  std::set<std::string> actions;
  bool passive = false;
  std::set<std::string> verb_words;
};

Clause parse_clause(const Words& w) {
  Clause c;
  auto before = [&](const char* a, const char* b) {  // a occurs somewhere before b
    const auto ia = std::find(w.begin(), w.end(), a), ib = std::find(w.begin(), w.end(), b);
    return ia != w.end() && ib != w.end() && ia < ib;
  };
  if (has_any(w, {"cover", "covers", "covered", "covering"})) {
    c.actions = {"cover"};
    c.verb_words = {"cover", "covers", "covered", "covering", "used"};
    c.passive = has(w, "covered") && !has(w, "used") && (before("was", "covered") || before("were", "covered") ||
                                                         before("got", "covered") || before("been", "covered"));
  } else if (has_any(w, {"put", "placed", "dropped"}) && has_any(w, {"into", "in", "inside"})) {
    c.actions = {"put_into"};
    c.verb_words = {"put", "placed", "dropped", "inside"};
  } else if (has_any(w, {"out", "removed"})) {
    c.actions = {"take_out"};
    c.verb_words = {"taken", "took", "out", "removed"};
  } else if (has_any(w, {"slid", "pushed", "dragged", "shoved"})) {
    c.actions = {"move"};
    c.verb_words = {"slid", "pushed", "dragged", "shoved"};
  } else if (has_any(w, {"moved", "picked", "placed", "carried", "relocated"})) {
    c.actions = {"pick_and_place", "move"};
    c.verb_words = {"moved", "picked", "placed", "carried", "relocated"};
  }
  return c;
}

Words tokens(const std::string& name) { return split(name); }
// Every word names a token of the object's name ("red mug" for red_mug).
bool names(const std::string& object, const std::set<std::string>& words) {
  const Words t = tokens(object);
  for (const auto& w : words)
    if (!has(t, w)) return false;
  return true;
}

}  // namespace

std::string describe(const Event& e) { return e.action + " " + e.object + (e.other.empty() ? "" : " " + e.other); }

std::optional<Reference> resolve_instruction(const std::string& instruction, const EventRecord& events,
                                             const std::function<bool(const std::string&)>& has_part) {
  std::set<std::string> object_words;  // every token of every name in the record
  for (const Event& e : events)
    for (const auto* n : {&e.object, &e.other})
      for (const auto& t : tokens(*n)) object_words.insert(t);

  const Words all = split(instruction);
  // The noun phrase ends at the relative pronoun ("the mug that ..."), else at the first verb.
  std::size_t cut = all.size();
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i] == "that" || all[i] == "which" || all[i] == "who") {
      cut = i;
      break;
    }
  // Without a pronoun ("the mug moved first") the clause starts at the first verb it knows.
  Words clause(all.begin() + static_cast<long>(cut < all.size() ? cut : 0), all.end());
  Clause c = parse_clause(clause);
  if (cut == all.size() && !c.actions.empty())
    for (std::size_t i = 0; i < all.size(); ++i)
      if (c.verb_words.count(all[i])) {
        cut = i;
        break;
      }
  const Words noun(all.begin(), all.begin() + static_cast<long>(cut));
  clause.assign(all.begin() + static_cast<long>(cut), all.end());

  std::set<std::string> wanted, other_wanted;
  Words part_words;
  for (const auto& t : noun) {
    if (object_words.count(t)) wanted.insert(t);
    else if (!filler().count(t) && !generic().count(t) && !is_ordinal(t)) part_words.push_back(t);
  }
  for (const auto& t : clause)
    if (object_words.count(t) && !c.verb_words.count(t)) other_wanted.insert(t);
  // An object it cannot name ("the banana") or a clause about no event it knows ("that was
  // thrown away") refers to nothing in the record.
  const bool generic_noun = std::any_of(noun.begin(), noun.end(), [](const std::string& t) { return generic().count(t) > 0; });
  if (wanted.empty() && !generic_noun) return std::nullopt;
  if (cut < all.size() && c.actions.empty()) return std::nullopt;

  // The events the clause speaks of, in record order; the object each one refers to.
  std::vector<int> pool;
  for (int i = 0; i < static_cast<int>(events.size()); ++i) {
    const Event& e = events[static_cast<std::size_t>(i)];
    if (!c.actions.empty() && !c.actions.count(e.action)) continue;
    const std::string& counterpart = c.passive ? e.object : e.other;
    if (!other_wanted.empty() && !names(counterpart, other_wanted)) continue;
    pool.push_back(i);
  }
  auto referred = [&](int i) -> const std::string& {
    const Event& e = events[static_cast<std::size_t>(i)];
    return c.passive ? e.other : e.object;
  };
  std::vector<int> matching;
  for (int i : pool)
    if (!referred(i).empty() && names(referred(i), wanted)) matching.push_back(i);
  if (matching.empty()) return std::nullopt;

  int chosen = matching.front();
  const int k = ordinal(clause);
  auto nth = [&](const std::vector<int>& v) { return k == -1 ? v.back() : k < static_cast<int>(v.size()) ? v[static_cast<std::size_t>(k)] : -1; };
  if (k != -2) {
    // "The mug that was moved first": the first move of all, if a mug made it; else the first
    // move of a mug.
    const int a = nth(pool);
    if (a >= 0 && names(referred(a), wanted)) chosen = a;
    else if (const int b = nth(matching); b >= 0) chosen = b;
    else return std::nullopt;
  }
  Reference r{referred(chosen), chosen};
  for (const auto& p : part_words)
    if (has_part(r.target + "." + p)) {
      r.target += "." + p;
      break;
    }
  return r;
}

}  // namespace bcse::oracle
