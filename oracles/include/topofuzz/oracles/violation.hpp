// How every oracle reports: the first violated rule, naming the element.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace topofuzz {

struct Violation {
  std::string oracle;   ///< which checker, e.g. "e_validity"
  std::string rule;     ///< which rule, e.g. "one_rotation_per_vertex"
  std::string message;  ///< what is wrong, naming the element

  [[nodiscard]] std::string to_string() const { return oracle + "/" + rule + ": " + message; }
};

/// nullopt when every rule holds.
using Verdict = std::optional<Violation>;

/// Thrown by CheckedMesh when an oracle disagrees.
class OracleFailure : public std::runtime_error {
 public:
  explicit OracleFailure(Violation v) : std::runtime_error(v.to_string()), violation_(std::move(v)) {}
  [[nodiscard]] const Violation& violation() const { return violation_; }

 private:
  Violation violation_;
};

}  // namespace topofuzz
