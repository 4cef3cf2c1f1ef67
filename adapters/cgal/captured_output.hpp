// What CGAL's validity checkers print, captured (they write to std::cout and std::cerr with
// their verbose flag) and cut to the lines that say what went wrong. No CGAL header.
#pragma once

#include <iostream>
#include <sstream>
#include <string>

namespace topofuzz::cgal {

/// A progress line of the HalfedgeDS checkers ("halfedge 12", "    is border halfedge",
/// "begin CGAL::…::is_valid( verb=true, …", "sum border halfedges …"), not a complaint.
inline bool progress(const std::string& line) {
  const std::size_t start = line.find_first_not_of(' ');
  if (start == std::string::npos) return true;
  const std::string t = line.substr(start);
  for (const char* word : {"halfedge ", "vertex ", "facet ", "face "})
    if (t.rfind(word, 0) == 0 &&
        t.find_first_not_of("0123456789", std::string(word).size()) == std::string::npos)
      return true;
  return t.rfind("begin CGAL::", 0) == 0 || t.rfind("end of CGAL::", 0) == 0 ||
         t == "is border halfedge" || t.rfind("sum border halfedges", 0) == 0;
}

/// Runs `f` with std::cout and std::cerr captured; returns what they got.
template <class Fn>
std::string captured(Fn&& f) {
  std::ostringstream sink;
  auto* out = std::cout.rdbuf(sink.rdbuf());
  auto* err = std::cerr.rdbuf(sink.rdbuf());
  try {
    f();
  } catch (...) {
    std::cout.rdbuf(out);
    std::cerr.rdbuf(err);
    throw;
  }
  std::cout.rdbuf(out);
  std::cerr.rdbuf(err);
  // Keep what went wrong: drop the checkers' "… is valid." progress lines and "NOT VALID"
  // summaries.
  std::istringstream lines(sink.str());
  std::string s, line;
  while (std::getline(lines, line)) {
    if (line.empty() || line.find("is valid.") != std::string::npos ||
        line.find("NOT VALID") != std::string::npos || progress(line))
      continue;
    s += (s.empty() ? "" : "\n") + line;
  }
  return s;
}

}  // namespace topofuzz::cgal
