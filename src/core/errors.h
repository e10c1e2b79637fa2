#pragma once
// Typed exceptions thrown at the library's entry points. The CLI maps them to exit codes.
#include <stdexcept>
#include <string>

namespace supple {

/// Base class of every error supple reports to a user.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An input file is missing, unreadable, corrupt or holds invalid data. The message names the file.
class InputError : public Error {
 public:
  InputError(const std::string& file, const std::string& reason)
      : Error(file + ": " + reason), file_(file), reason_(reason) {}
  const std::string& file() const { return file_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_, reason_;
};

/// An output could not be written. The message names the file.
class OutputError : public Error {
 public:
  OutputError(const std::string& file, const std::string& reason) : Error(file + ": " + reason) {}
};

/// An argument or option is out of its valid range, or data passed in code is invalid.
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

/// Some inputs of a batch failed (each was reported); the others completed.
class BatchError : public Error {
 public:
  using Error::Error;
};

}  // namespace supple

/// Throws supple::InvalidArgument with file and line when `cond` is false.
#define SUPPLE_CHECK(cond, msg)                                                              \
  do {                                                                                       \
    if (!(cond))                                                                             \
      throw ::supple::InvalidArgument(std::string(msg) + " (" + __FILE__ + ":" +             \
                                      std::to_string(__LINE__) + ")");                       \
  } while (0)
