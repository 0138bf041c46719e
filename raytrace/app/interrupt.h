// Ctrl-C as a request, not a kill: while an InterruptWatch lives, SIGINT sets a flag the
// render loop polls between tiles, so the driver can write what it has (marked partial)
// and keep every finished frame. A second Ctrl-C kills as usual.
#pragma once

#include <atomic>

namespace walk::rt {

class InterruptWatch {
 public:
  InterruptWatch();
  ~InterruptWatch();
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;

  const std::atomic<bool>* flag() const;
  bool interrupted() const { return flag()->load(); }
};

}  // namespace walk::rt
