// Weight lists of the command line: `--mix V:2,X:1,E:6,D:3,C:3,K:1` (operators; C: composite
// statements; K: compact statements) and
// `--corners same-gap:1,same-face:1,any:2` (how INSERTEDGE draws its second corner).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "topofuzz/fuzz/campaign.hpp"

namespace topofuzz::cli {

/// Weights named by `keys`, from "KEY:N,KEY:N,…" (a missing key weighs 0); nullopt when a
/// key is unknown, a weight is not a whole number, or all weights are 0.
inline std::optional<std::vector<unsigned>> parse_weights(const std::string& text,
                                                          const std::vector<std::string>& keys) {
  std::vector<unsigned> w(keys.size(), 0);
  std::size_t pos = 0;
  unsigned total = 0;
  while (pos < text.size()) {
    const std::size_t comma = text.find(',', pos);
    const std::string item =
        text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    pos = comma == std::string::npos ? text.size() : comma + 1;
    const auto colon = item.find(':');
    if (colon == std::string::npos) return std::nullopt;
    const std::string key = item.substr(0, colon), value = item.substr(colon + 1);
    std::size_t k = 0;
    while (k < keys.size() && keys[k] != key) ++k;
    if (k == keys.size() || value.empty() || value.size() > 6 ||
        value.find_first_not_of("0123456789") != std::string::npos)
      return std::nullopt;
    w[k] = static_cast<unsigned>(std::stoul(value));
    total += w[k];
  }
  if (total == 0) return std::nullopt;
  return w;
}

inline bool parse_mix(const std::string& text, gen::OperatorMix& mix) {
  const auto w = parse_weights(text, {"V", "X", "E", "D", "C", "K"});
  if (!w) return false;
  mix = gen::OperatorMix{(*w)[0], (*w)[1], (*w)[2], (*w)[3], (*w)[4], (*w)[5]};
  return true;
}

inline bool parse_corners(const std::string& text, gen::CornerMix& corners) {
  const auto w = parse_weights(text, {"same-gap", "same-face", "any"});
  if (!w) return false;
  corners = gen::CornerMix{(*w)[0], (*w)[1], (*w)[2]};
  return true;
}

}  // namespace topofuzz::cli
