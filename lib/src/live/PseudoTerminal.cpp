#include "PseudoTerminal.h"

#include <rbpf/core/Errors.h>

#include <fcntl.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace rbpf::live::detail {

int openRawPty(const std::string& who, std::string& slave) {
    const int fd = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (fd < 0) throw IoError(who + ": posix_openpt: " + std::strerror(errno));
    char name[128];
    if (::grantpt(fd) != 0 || ::unlockpt(fd) != 0 || ::ptsname_r(fd, name, sizeof name) != 0) {
        const std::string why = std::strerror(errno);
        ::close(fd);
        throw IoError(who + ": cannot set up the pty: " + why);
    }
    termios tio{};
    if (::tcgetattr(fd, &tio) == 0) {
        ::cfmakeraw(&tio);
        ::tcsetattr(fd, TCSANOW, &tio);
    }
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    ::fcntl(fd, F_SETFD, FD_CLOEXEC);
    slave = name;
    return fd;
}

std::string replaceSymlink(const std::string& link, const std::string& target) {
    namespace fs = std::filesystem;
    const fs::path tmp = link + ".new";
    std::error_code ec;
    fs::remove(tmp, ec);
    fs::create_symlink(target, tmp, ec);
    if (!ec) fs::rename(tmp, link, ec);
    return ec ? ec.message() : std::string();
}

}  // namespace rbpf::live::detail
