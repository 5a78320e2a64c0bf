#include "interruption.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

namespace grainlog::app {
namespace {

// A signal handler can only reach static storage: the message is built
// once, before the handlers are installed, and written with write(2).
char message[4096];
size_t message_length = 0;

extern "C" void onInterrupt(int signal_number) {
  if (message_length > 0) {
    const ssize_t ignored = ::write(STDERR_FILENO, message, message_length);
    (void)ignored;
  }
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

}  // namespace

void announceResumeOnInterrupt(const std::string& dir) {
  const std::string text = "\ngrainlog-sim: interrupted; the run log in " + dir +
                           " is resumable from its last snapshot: grainlog-sim --resume " + dir +
                           " (a log stopped before its first snapshot asks to be started again)\n";
  message_length = std::min(text.size(), sizeof message);
  std::memcpy(message, text.data(), message_length);
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

}  // namespace grainlog::app
