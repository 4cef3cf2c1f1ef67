// How every oracle reports: the first violated rule, naming the element.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace topofuzz {

struct Violation {
  std::string oracle;   ///< which checker, e.g. "e_validity"
  std::string rule;     ///< which rule, e.g. "one_rotation_per_vertex"
  std::string message;  ///< what is wrong, naming the element

  [[nodiscard]] std::string to_string() const { return oracle + "/" + rule + ": " + message; }
};

/// nullopt when every rule holds.
using Verdict = std::optional<Violation>;

/// Rule mutants: the rule named by the environment variable TOPOFUZZ_DISABLE_RULE
/// ("oracle/rule", or "*/rule" for every oracle) never fires: an oracle that finds it broken
/// reports nothing (returns "valid" from where it found it; CheckedMesh goes on). Used by
/// tests/rule_mutants.py to show that each rule's negative test fails without the rule. Only
/// a violation pays for the lookup; a run with it set says so on stderr once.
inline bool rule_disabled(std::string_view oracle, std::string_view rule) {
  static const std::string disabled = [] {
    const char* v = std::getenv("TOPOFUZZ_DISABLE_RULE");
    std::string s = v ? v : "";
    if (!s.empty())
      std::fprintf(stderr, "topofuzz: oracle rule %s is disabled (TOPOFUZZ_DISABLE_RULE): a rule mutant\n",
                   s.c_str());
    return s;
  }();
  if (disabled.empty()) return false;
  const std::size_t slash = disabled.find('/');
  if (slash == std::string::npos || std::string_view(disabled).substr(slash + 1) != rule) return false;
  const std::string_view o = std::string_view(disabled).substr(0, slash);
  return o == "*" || o == oracle;
}

/// The verdict of a broken rule: its violation, or nothing when a rule mutant disables it.
inline std::optional<Violation> violated(std::string oracle, std::string rule, std::string message) {
  if (rule_disabled(oracle, rule)) return std::nullopt;
  return Violation{std::move(oracle), std::move(rule), std::move(message)};
}

/// Thrown by CheckedMesh when an oracle disagrees.
class OracleFailure : public std::runtime_error {
 public:
  explicit OracleFailure(Violation v) : std::runtime_error(v.to_string()), violation_(std::move(v)) {}
  [[nodiscard]] const Violation& violation() const { return violation_; }

 private:
  Violation violation_;
};

}  // namespace topofuzz
