#pragma once
// A small POSIX serial port: opens a tty (a real /dev/ttyUSB0 or a pty slave) raw, 8N1, no
// flow control, at a given baud. Reads and writes wait with poll() up to a timeout. Errors and
// end-of-file (the device vanished) throw rbpf::IoError naming the path. One user at a time.

#include <cstddef>
#include <cstdint>
#include <string>

namespace rbpf::live {

class SerialPort {
   public:
    SerialPort() = default;
    ~SerialPort() { close(); }
    SerialPort(const SerialPort&) = delete;
    SerialPort& operator=(const SerialPort&) = delete;

    /// Opens `path` raw 8N1 at `baud` (one of the standard termios rates, e.g. 115200).
    /// Throws IoError if it cannot be opened or configured, ConfigError for an unknown baud.
    void open(const std::string& path, int baud = 115200);
    void close();
    bool isOpen() const { return fd_ >= 0; }
    const std::string& path() const { return path_; }

    /// Reads up to `n` bytes, waiting at most `timeout_ms` for the first; returns 0 on timeout.
    /// Throws IoError on a read error, a hang-up or end-of-file.
    std::size_t read(std::uint8_t* buf, std::size_t n, int timeout_ms);

    /// Writes all `n` bytes within `timeout_ms`; throws IoError on error or timeout.
    void write(const std::uint8_t* data, std::size_t n, int timeout_ms = 200);

   private:
    int fd_ = -1;
    std::string path_;
};

}  // namespace rbpf::live
