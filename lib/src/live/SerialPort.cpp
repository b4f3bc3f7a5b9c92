#include <rbpf/core/Errors.h>
#include <rbpf/live/SerialPort.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

namespace rbpf::live {
namespace {

speed_t baudConstant(int baud) {
    switch (baud) {
        case 9600:
            return B9600;
        case 19200:
            return B19200;
        case 38400:
            return B38400;
        case 57600:
            return B57600;
        case 115200:
            return B115200;
        case 230400:
            return B230400;
        case 460800:
            return B460800;
        case 921600:
            return B921600;
        default:
            throw ConfigError("serial baud: unsupported rate " + std::to_string(baud));
    }
}

std::string errnoText() { return std::strerror(errno); }

}  // namespace

void SerialPort::open(const std::string& path, int baud) {
    close();
    const speed_t speed = baudConstant(baud);
    const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw IoError::at(path, 0, "cannot open serial port: " + errnoText());
    termios tio{};
    if (::tcgetattr(fd, &tio) != 0) {
        const std::string why = errnoText();
        ::close(fd);
        throw IoError::at(path, 0, "not a serial port: " + why);
    }
    // Raw 8N1, no flow control, receiver on, modem lines ignored (HARDWARE.md 1.1).
    ::cfmakeraw(&tio);
    tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS | CSIZE);
    tio.c_cflag |= CS8 | CLOCAL | CREAD;
    tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
    tio.c_cc[VMIN] = 0;
    tio.c_cc[VTIME] = 0;
    ::cfsetispeed(&tio, speed);
    ::cfsetospeed(&tio, speed);
    if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
        const std::string why = errnoText();
        ::close(fd);
        throw IoError::at(path, 0, "cannot configure serial port: " + why);
    }
    ::tcflush(fd, TCIOFLUSH);
    fd_ = fd;
    path_ = path;
}

void SerialPort::close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
}

std::size_t SerialPort::read(std::uint8_t* buf, std::size_t n, int timeout_ms) {
    if (fd_ < 0) throw IoError::at(path_, 0, "serial port is not open");
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, timeout_ms);
    if (r < 0) {
        if (errno == EINTR) return 0;
        throw IoError::at(path_, 0, "poll failed: " + errnoText());
    }
    if (r == 0) return 0;
    if (p.revents & POLLIN) {
        const ssize_t got = ::read(fd_, buf, n);
        if (got > 0) return static_cast<std::size_t>(got);
        if (got < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
        throw IoError::at(path_, 0,
                          got == 0 ? "end of file (device gone)" : "read failed: " + errnoText());
    }
    // POLLHUP / POLLERR / POLLNVAL without data: the device went away.
    throw IoError::at(path_, 0, "device hung up");
}

void SerialPort::write(const std::uint8_t* data, std::size_t n, int timeout_ms) {
    if (fd_ < 0) throw IoError::at(path_, 0, "serial port is not open");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    std::size_t done = 0;
    while (done < n) {
        const ssize_t w = ::write(fd_, data + done, n - done);
        if (w > 0) {
            done += static_cast<std::size_t>(w);
            continue;
        }
        if (w < 0 && errno != EAGAIN && errno != EINTR)
            throw IoError::at(path_, 0, "write failed: " + errnoText());
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                              deadline - std::chrono::steady_clock::now())
                              .count();
        if (left <= 0) throw IoError::at(path_, 0, "write timed out");
        pollfd p{fd_, POLLOUT, 0};
        if (::poll(&p, 1, static_cast<int>(left)) < 0 && errno != EINTR)
            throw IoError::at(path_, 0, "poll failed: " + errnoText());
        if (p.revents & (POLLHUP | POLLERR | POLLNVAL))
            throw IoError::at(path_, 0, "device hung up");
    }
}

}  // namespace rbpf::live
