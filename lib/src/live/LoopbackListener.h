#pragma once

// The server side the lidar simulators share: a TCP socket listening on 127.0.0.1.

#include <cstdint>
#include <string>

namespace rbpf::live::detail {

/// Binds and listens on 127.0.0.1:`port` (0: a free port); returns the socket and sets
/// `bound_port`. IoError naming `who` and the port on failure.
int listenOnLoopback(std::uint16_t port, const std::string& who, std::uint16_t& bound_port);

}  // namespace rbpf::live::detail
