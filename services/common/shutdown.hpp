#pragma once
// Ctrl-C and SIGTERM ask a service to stop; its loops poll stop_requested()
// between bounded waits, then close their participant cleanly.

namespace windpitch::services {

// Installs the handlers for SIGINT and SIGTERM (call once, at start).
void install_stop_handlers();
bool stop_requested();

}  // namespace windpitch::services
