// Ctrl-C as a request, not a kill: while an InterruptWatch lives, SIGINT sets a flag the
// program polls between pieces of work (walk-render between tiles, so a driver can write
// what it has, marked partial, and keep every finished frame; walk-preview's --video
// between frames, so it can remove its unfinished file). A second Ctrl-C kills as usual.
#pragma once

#include <atomic>

namespace walk {

class InterruptWatch {
 public:
  InterruptWatch();
  ~InterruptWatch();
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;

  const std::atomic<bool>* flag() const;
  bool interrupted() const { return flag()->load(); }
};

}  // namespace walk
