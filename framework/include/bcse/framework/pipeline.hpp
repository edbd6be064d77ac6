// Pipeline files: stage instances and the episode program, parsed with source
// positions, merged along `extends:`, then validated against the registry.
#pragma once

#include "bcse/framework/diagnostics.hpp"
#include "bcse/framework/expr.hpp"
#include "bcse/framework/registry.hpp"
#include "bcse/params.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace bcse {

/// A parameter value as written, before it is checked against the declaration.
struct RawValue {
  enum class Kind { Scalar, List, Other } kind = Kind::Scalar;
  std::string scalar;             ///< Scalar: the text as written
  bool quoted = false;            ///< Scalar written in quotes: always a string
  std::vector<RawValue> items;    ///< List
  Loc loc;
  std::filesystem::path base_dir; ///< folder of the file that set it (for Path params)
};

struct StageDecl {
  std::string name;
  std::string plugin;
  Loc loc;         ///< of the instance's key
  Loc plugin_loc;  ///< of the plugin value
  std::map<std::string, std::pair<Loc, RawValue>> params;  ///< key position, value
  // After validation:
  const StageType* type = nullptr;
  Params resolved;
};

struct Binding {
  std::string port;
  std::string value;
  Loc loc;
  bool implicit = false;  ///< port bound to the value of its own name
};

/// A condition: an expression (see expr.hpp). `value`/`negate` also hold a
/// plain `NAME` or `not NAME` (and the name of `result.cause`).
struct Condition {
  std::string value;
  bool negate = false;  ///< written as "not NAME"
  Loc loc;
  ExprPtr expr;  ///< null only for `result.cause` (a value name)
  std::string text() const { return expr ? to_string(*expr) : value; }
};

/// `set:` one value to an expression.
struct Assignment {
  std::string value;
  ExprPtr expr;
  Loc loc;  ///< of the value's key
};

struct Step {
  enum class Kind { Call, If, Loop, Set, For, Run, Break } kind = Kind::Call;
  Loc loc;
  std::string path;  ///< "program[2].else[0]", stable in records; "NAME[0]" inside sub-program NAME
  // Call (stage.op) / Run (sub-program in `stage`, its name's place in stage_loc)
  std::string stage, op;
  Loc stage_loc;
  std::vector<Binding> in, out;  ///< Run: sub-program port -> caller value
  // If / Loop / For
  Condition cond;  ///< If: the condition; Loop, For: `until` (For: optional, null expr)
  std::vector<Step> then_steps, else_steps;  ///< Loop, For: body in then_steps
  std::string loop_name;
  std::int64_t budget = 0;  ///< For: 0 = no cap (a list); a range needs one
  Loc budget_loc;
  // Set
  std::vector<Assignment> sets;
  // For: `for: var`, `in: list value or range(...)`, `index: name`, `reverse: true`
  std::string var, index_var;
  Loc var_loc;
  ExprPtr over;
  bool reverse = false;
};

/// A named sub-program: typed inputs and outputs, its own scope of values.
struct PortDecl {
  std::string name, type;
  Loc loc;
};
struct SubProgram {
  std::string name;
  Loc loc;
  std::vector<PortDecl> in, out;
  std::vector<Step> body;
  std::map<std::string, std::string> value_types;  ///< after validation
};

struct Pipeline {
  std::filesystem::path file;  ///< the file given by the user
  std::vector<std::filesystem::path> chain;  ///< that file and what it extends, base last
  std::string name, description;
  std::vector<StageDecl> stages;  ///< in order of first declaration
  std::vector<Step> program;
  Loc program_loc;
  std::vector<SubProgram> subprograms;  ///< `subprograms:`, in order of first declaration
  std::optional<Condition> success;  ///< result.success
  std::optional<Condition> cause;    ///< result.cause: a string value explaining a failed episode
  std::vector<std::pair<std::string, Loc>> record;  ///< result.record
  std::vector<std::filesystem::path> plugin_path;  ///< absolute
  std::map<std::string, std::string> value_types;  ///< after validation: every value's type
  Diagnostics override_errors;  ///< bad --set entries, reported with the validation errors

  const StageDecl* stage(const std::string& name) const;
  StageDecl* stage(const std::string& name);
  const SubProgram* subprogram(const std::string& name) const;
};

/// `--set stage.param=value` or `--set loop.budget=N` from the command line.
struct Override {
  std::string key, value;
};

/// Parses `file` and every file it extends; applies overrides. Throws LoadError
/// with every problem found.
Pipeline parse_pipeline(const std::filesystem::path& file, const std::vector<Override>& overrides = {});

/// The same, for pipeline text that claims to come from `file` (fuzzing, tests).
Pipeline parse_pipeline_text(const std::string& text, const std::filesystem::path& file);

/// Checks a parsed pipeline against the registry and resolves params, port
/// bindings and value types. Throws LoadError with every problem found.
void validate_pipeline(Pipeline& p, const Registry& registry);

/// Checks a stage's written params against its type's declarations (st.type
/// must be set) and fills st.resolved, defaults included.
void resolve_params(StageDecl& st, Diagnostics& d);

/// parse + validate.
Pipeline load_pipeline(const std::filesystem::path& file, const Registry& registry,
                       const std::vector<Override>& overrides = {});

/// The resolved pipeline in canonical YAML: what `bcse run` records.
std::string to_yaml(const Pipeline& p);

}  // namespace bcse
