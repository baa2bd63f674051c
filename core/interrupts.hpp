#pragma once
/// @file
/// What SIGINT and SIGTERM do to a ctrlbench command: remove every registered scratch path
/// (temporaries of atomic writes, a page's traces, figure directories) and kill every
/// registered child's process group (core/scratch.hpp), then exit 128 + the signal (130 for
/// SIGINT, 143 for SIGTERM). A result that was being replaced keeps its old contents: its
/// new version only ever lived in a temporary.
///
/// No signal handler runs this: the two signals are blocked in every thread, and one thread
/// waits for them with sigwait, so the clean-up is ordinary code (locks, remove_all) and
/// cannot interrupt a thread that holds the registry's lock.

namespace ctrlbench {

/// Blocks SIGINT and SIGTERM in the calling thread and so in every thread started after it,
/// and starts the thread that waits for them. Call once, from main, before any other thread
/// starts. A signal ignored when the process started (`nohup`, a background job of a script)
/// stays ignored. Children created later inherit the blocked mask: a fork that runs work
/// should call `unblock_interrupts_in_child()`.
void handle_interrupts();

/// In a forked child: SIGINT and SIGTERM unblocked again, with their default action (the
/// child has no waiting thread).
void unblock_interrupts_in_child();

}  // namespace ctrlbench
