#pragma once

// What the serial-device simulators (Kobuki, Hokuyo on USB, SICK LMS2xx) share: a pseudo-terminal
// whose slave a driver opens like a real /dev/ttyUSB0, and the udev-style link to it.

#include <string>

namespace rbpf::live::detail {

/// A new pty master, raw (no echo, no translation: set before any driver opens the slave),
/// non-blocking (an unread pty never stalls the simulator) and close-on-exec. Sets `slave` to the
/// slave's path. IoError naming `who` on failure.
int openRawPty(const std::string& who, std::string& slave);

/// Points `link` at `target` atomically (made beside it, renamed over it), so a driver never
/// sees a half-made link. Returns the error text, empty on success.
std::string replaceSymlink(const std::string& link, const std::string& target);

}  // namespace rbpf::live::detail
