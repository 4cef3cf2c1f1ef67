// ops_fuzzer: bytes decoded as statements (every input is a valid sequence), applied to every
// face policy and the adjacency model in one Lockstep (oracles/lockstep.hpp). A statement is a
// minimal operator (gen::ByteDecoder) or, one in eight, a composite statement of the catalog
// (docs/composites.md) drawn with composite/draw.hpp and run as its program, then checked by
// its own postcondition, or `compact` (when some id is dead; the statements after it decode
// against the renumbered mesh). The incremental oracles run after every operator, the whole-mesh
// oracles every 8 operators, and every oracle on the final state. Nothing is allocated for the
// reproducer unless something fails: a disagreement prints the sequence as .ops text and
// aborts.
//
// Under libFuzzer, LLVMFuzzerCustomMutator mutates whole statements (the byte range each one
// reads, found by decoding the input on a plain mesh): it drops one, repeats one, moves one, or
// lets libFuzzer mutate the bytes of one statement only; one mutation in four is libFuzzer's own
// on the whole input. Every result is still a valid sequence, as every input is.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "topofuzz/composite/draw.hpp"
#include "topofuzz/fuzz/byte_decoder.hpp"
#include "topofuzz/oracles/composite_check.hpp"
#include "topofuzz/oracles/lockstep.hpp"

namespace {

constexpr int kMaxStatements = 64;
constexpr unsigned kCheckEvery = 8;
constexpr topofuzz::Index kMaxVertices = 16, kMaxEdges = 48;

/// A statement as decoded: a minimal operator or a composite.
struct Decoded {
  topofuzz::Op op;
  std::optional<topofuzz::CompositeOp> composite;
  bool compact = false;  ///< Mesh::compact() (then `op` and `composite` are unused)
};

/// Decodes the next statement on `rs` (a composite's program and prediction into `program`
/// and `prediction`).
Decoded next_statement(topofuzz::gen::ByteDecoder& in, const topofuzz::RotationSystem& rs,
                       const topofuzz::HoleFlags& holes, topofuzz::Expansion& program,
                       topofuzz::CompositePrediction& prediction) {
  using namespace topofuzz;
  std::optional<CompositeOp> composite;
  if (in.byte() % 8 == 7) {  // a composite statement, when one applies here, or compact
    const std::size_t which = in.byte() % (kCompositeKinds + 1);
    if (which == kCompositeKinds) {
      if (rs.vertex_id_bound() != rs.vertex_count() || rs.edge_id_bound() != rs.edge_count())
        return Decoded{Op{}, std::nullopt, true};  // only when some id is dead
      return Decoded{in.next_op(rs, kMaxVertices, kMaxEdges), std::nullopt};
    }
    const CompositeKind kind = composite_catalog()[which].kind;
    std::mt19937_64 rng(in.word() | (std::uint64_t{in.word()} << 16));
    composite =
        draw_applicable(rng, rs, holes, kind, kMaxVertices, kMaxEdges, &program, &prediction);
  }
  if (composite) return Decoded{Op{}, std::move(composite)};
  return Decoded{in.next_op(rs, kMaxVertices, kMaxEdges), std::nullopt};
}

[[noreturn]] void report(const std::vector<Decoded>& statements, const char* what) {
  bool composites = false;
  for (const Decoded& s : statements)
    composites = composites || s.composite.has_value() || s.compact;
  std::fprintf(stderr, "ops_fuzzer: %s\nreproducer (.ops):\ntopofuzz-ops %d\n", what,
               composites ? 2 : 1);
  for (const Decoded& s : statements)
    std::fprintf(stderr, "%s\n",
                 (s.compact     ? std::string("compact")
                  : s.composite ? topofuzz::to_string(*s.composite)
                                : topofuzz::to_string(s.op))
                     .c_str());
  std::abort();
}

/// Where each statement of `data` starts (decoded on a plain mesh, nothing checked), and the
/// end of the last one.
std::vector<std::size_t> statement_starts(const std::uint8_t* data, std::size_t size) {
  using namespace topofuzz;
  std::vector<std::size_t> starts;
  ImplicitMesh m;
  HoleFlags holes;
  gen::ByteDecoder in(data, size);
  Expansion program;
  CompositePrediction prediction;
  for (int i = 0; i < kMaxStatements && !in.empty(); ++i) {
    starts.push_back(in.position());
    const Decoded s = next_statement(in, m.rotations(), holes, program, prediction);
    if (s.compact) {
      holes.rename(m.compact());
      continue;
    }
    if (!s.composite) {
      holes.apply(m, s.op);
      continue;
    }
    run_program(
        program, holes, [&]() -> const RotationSystem& { return m.rotations(); },
        [&](const Op& x) { holes.apply(m, x); });
  }
  starts.push_back(std::min(in.position(), size));
  return starts;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace topofuzz;
  static const std::vector<std::string> kPolicies = {"implicit", "linear", "balanced", "hybrid"};
  LockstepOptions schedule;
  schedule.check_every = kCheckEvery;
  Lockstep lockstep(kPolicies, schedule);
  HoleFlags holes;  // the flag rule depends on the rotations only: one set for every policy
  gen::ByteDecoder in(data, size);
  static std::vector<Decoded> statements;  // kept between inputs: its storage is reused
  statements.clear();
  Expansion program;
  CompositePrediction prediction;
  for (int i = 0; i < kMaxStatements && !in.empty(); ++i) {
    statements.push_back(next_statement(in, lockstep.rotations(), holes, program, prediction));
    const Decoded& s = statements.back();
    try {
      if (s.compact)
        holes.rename(lockstep.compact());
      else if (s.composite)
        (void)apply_planned_composite(lockstep, *s.composite, holes, std::move(program),
                                      prediction, [&](const Op& x) { holes.apply(lockstep, x); });
      else
        holes.apply(lockstep, s.op);
    } catch (const TopologyError& e) {
      report(statements, e.what());  // the decoder only makes valid statements
    } catch (const OracleFailure& e) {
      report(statements, e.what());
    }
  }
  try {
    lockstep.finish();
  } catch (const OracleFailure& e) {
    report(statements, e.what());
  }
  return 0;
}

// libFuzzer's byte mutator; weak, so that the replay driver (replay_main.cpp), which has none,
// links: the custom mutator below runs only under libFuzzer.
extern "C" __attribute__((weak)) std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size,
                                                               std::size_t max_size);

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max_size, unsigned int seed) {
  std::minstd_rand rng(seed);
  const std::vector<std::size_t> starts = statement_starts(data, size);
  const std::size_t n = starts.size() - 1;  // statements
  const unsigned what = n == 0 ? 3 : static_cast<unsigned>(rng() % 5);
  std::vector<std::uint8_t> out(data, data + size);
  auto chunk = [&](std::size_t i) {
    return std::vector<std::uint8_t>(data + starts[i], data + starts[i + 1]);
  };
  switch (what) {
    case 0: {  // drop a statement
      const std::size_t i = rng() % n;
      out.erase(out.begin() + static_cast<std::ptrdiff_t>(starts[i]),
                out.begin() + static_cast<std::ptrdiff_t>(starts[i + 1]));
      break;
    }
    case 1: {  // repeat a statement
      const std::size_t i = rng() % n;
      const auto c = chunk(i);
      out.insert(out.begin() + static_cast<std::ptrdiff_t>(starts[i + 1]), c.begin(), c.end());
      break;
    }
    case 2: {  // move a statement elsewhere
      const std::size_t i = rng() % n, j = rng() % (n + 1);
      const auto c = chunk(i);
      out.erase(out.begin() + static_cast<std::ptrdiff_t>(starts[i]),
                out.begin() + static_cast<std::ptrdiff_t>(starts[i + 1]));
      const std::size_t at = j <= i ? starts[j] : starts[j] - c.size();
      out.insert(out.begin() + static_cast<std::ptrdiff_t>(std::min(at, out.size())), c.begin(),
                 c.end());
      break;
    }
    case 3: {  // libFuzzer's mutation of one statement's bytes (or of the whole input)
      if (!LLVMFuzzerMutate) return size;
      if (n == 0) return LLVMFuzzerMutate(data, size, max_size);
      const std::size_t i = rng() % n;
      std::vector<std::uint8_t> c = chunk(i);
      const std::size_t room = max_size - (size - c.size());
      c.resize(std::max<std::size_t>(room, c.size()));
      const std::size_t len = LLVMFuzzerMutate(c.data(), starts[i + 1] - starts[i], room);
      c.resize(len);
      out.erase(out.begin() + static_cast<std::ptrdiff_t>(starts[i]),
                out.begin() + static_cast<std::ptrdiff_t>(starts[i + 1]));
      out.insert(out.begin() + static_cast<std::ptrdiff_t>(starts[i]), c.begin(), c.end());
      break;
    }
    default:
      if (!LLVMFuzzerMutate) return size;
      return LLVMFuzzerMutate(data, size, max_size);
  }
  if (out.size() > max_size) out.resize(max_size);
  std::memcpy(data, out.data(), out.size());
  return out.size();
}
