// Ctrl-C during a render: the first SIGINT asks the renderer to stop after the tiles in flight
// (it still writes what is done); a second one, a second or more after the first, ends the
// process at once (death by SIGINT); one sooner is ignored.
#pragma once

#include <atomic>

namespace luz::cli {

// Installs the handler; the flag becomes true on the first SIGINT.
const std::atomic<bool>& install_interrupt_handler();

}  // namespace luz::cli
