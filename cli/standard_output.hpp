#pragma once
/// @file
/// The standard output is an output like a file: a table, a CSV (`export` without `-o`, `demo
/// --csv -`) or a verdict that did not reach it must not end in exit 0. Both the C++ and the C
/// stream are buffered, so a failure may only show when they are flushed, before the exit.

namespace ctrlbench::cli {

/// Flushes std::cout and stdout; throws OutputError ("cannot write the standard output: No
/// space left on device") if anything written to either was lost.
void flush_standard_output();

}  // namespace ctrlbench::cli
