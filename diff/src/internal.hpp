// What the lockstep (engine.cpp) shares with the native lockstep (native.cpp): events as JSON
// for a worker's pipe, and the event of a worker that died.
#pragma once

#include <fmt/format.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "topofuzz/diff/engine.hpp"
#include "worker.hpp"

namespace topofuzz::diff {

nlohmann::json to_json(const Event& e);
Event event_of(const nlohmann::json& j);
/// The crash, hang or leak event of a worker that did not finish (statement and op unset);
/// `phase` says what it was doing.
Event death_event(const WorkerExit& w, unsigned timeout_seconds, const std::string& phase);
/// Eight hex digits of a signature (FNV-1a): the stable part of a finding's id.
inline std::string hex8(const std::string& s) {
  std::uint32_t h = 2166136261u;
  for (unsigned char c : s) h = (h ^ c) * 16777619u;
  return fmt::format("{:08x}", h);
}

}  // namespace topofuzz::diff
