// The one error style of the kernel: a rejected call throws TopologyError and leaves the
// mesh exactly as it was before the call.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace topofuzz {

/// Why an operator or query was rejected.
enum class ErrorCode {
  no_such_vertex,       ///< the vertex id was never created
  vertex_deleted,       ///< the vertex was deleted
  no_such_edge,         ///< the edge id was never created (or the dart id is out of range)
  edge_deleted,         ///< the edge was deleted
  vertex_not_isolated,  ///< DELETEVERTEX on a vertex that still has darts
  corner_not_isolated,  ///< a corner `v<i>` names a vertex that has darts
  id_space_exhausted,   ///< no more ids fit in 32 bits
  precondition_failed,  ///< a composite operator's precondition does not hold (composite/)
};

/// A short stable name of the code, e.g. "vertex_not_isolated".
std::string_view error_code_name(ErrorCode code);

/// Thrown by every rejected kernel call. The mesh is left unchanged.
class TopologyError : public std::runtime_error {
 public:
  TopologyError(ErrorCode code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  [[nodiscard]] ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace topofuzz
