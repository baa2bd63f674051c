#pragma once
/// @file
/// The exception for an output that could not be written: a full disk, a file size limit, a
/// standard output that is full or closed. Neither bad input (exit 2) nor a bug of ctrlbench
/// (exit 3): the command line exits 4 with the message, which names the file and the errno text.

#include <stdexcept>

namespace ctrlbench {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ctrlbench
