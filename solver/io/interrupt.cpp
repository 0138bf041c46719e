#include "solver/io/interrupt.h"

#include <csignal>

namespace walk {

namespace {
// A signal handler can reach nothing but a static; this one flag is the only one.
std::atomic<bool> interrupt_requested{false};
struct sigaction previous_action;

void on_interrupt(int) {
  interrupt_requested.store(true);
  sigaction(SIGINT, &previous_action, nullptr);  // the next Ctrl-C is the default one
}
}  // namespace

InterruptWatch::InterruptWatch() {
  interrupt_requested.store(false);
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous_action);
}

InterruptWatch::~InterruptWatch() {
  sigaction(SIGINT, &previous_action, nullptr);
}

const std::atomic<bool>* InterruptWatch::flag() const {
  return &interrupt_requested;
}

}  // namespace walk
