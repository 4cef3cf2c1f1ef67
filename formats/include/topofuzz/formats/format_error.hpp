// The one error of every reader: names the file, the line (0 when the file as a whole is at
// fault) and the reason. Rendered as `FILE:LINE: message` (contracts §3).
#pragma once

#include <stdexcept>
#include <string>

namespace topofuzz {

class FormatError : public std::runtime_error {
 public:
  FormatError(std::string file, int line, const std::string& message)
      : std::runtime_error(render(file, line, message)),
        file_(std::move(file)),
        line_(line),
        message_(message) {}

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::string& message() const { return message_; }

  static std::string render(const std::string& file, int line, const std::string& message) {
    return line > 0 ? file + ":" + std::to_string(line) + ": " + message : file + ": " + message;
  }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

}  // namespace topofuzz
