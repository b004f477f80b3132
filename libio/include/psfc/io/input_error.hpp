// The one error type of every psfc input: a fault in a file, at a JSON path, with what was
// expected. Every loader of the toolkit (fields, rule tables, experiments, checkpoints, swarm
// states) throws it, and every tool prints what() as one line and exits with status 2.
//
//   try { ... } catch (const psfc::io::InputError& e) {
//     std::cerr << e.what() << "\n";   // "field01.json: /start/2: expected a finite number"
//   }
#pragma once

#include <stdexcept>
#include <string>

namespace psfc::io {

// A fault in an input file. what() is "FILE: JSON_PATH: message"; the path is a JSON pointer
// (RFC 6901, "/bbcs/0/codes/obs/2"), shown as "(root)" for the document itself. what() is one
// line: control characters in any part (a key holding a newline) are shown escaped ("\n").
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string json_path, std::string message);
  const std::string& file() const noexcept { return file_; }            // as given to the reader
  const std::string& json_path() const noexcept { return json_path_; }  // "" = whole document
  const std::string& message() const noexcept { return message_; }      // what was wrong/expected

 private:
  std::string file_;
  std::string json_path_;
  std::string message_;
};

}  // namespace psfc::io
