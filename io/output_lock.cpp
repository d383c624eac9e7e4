#include "output_lock.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <stdexcept>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "config_reader.hpp"

namespace hxtube {

OutputLock::OutputLock(const std::string& path, const std::string& option) : lock_path_(path + ".lock") {
    // The holder unlinks the lock file before it lets go, so a lock taken on a file that is no
    // longer at the path is stale: open again until the locked file is the one at the path.
    for (;;) {
        fd_ = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd_ < 0)
            throw std::runtime_error(fmt::format("cannot create the lock {}: {}", lock_path_, std::strerror(errno)));
        if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
            ::close(fd_);
            fd_ = -1;
            throw ConfigError(option, fmt::format("error: another process is writing {} (it holds {}); wait for it, or "
                                                  "use another {}", path, lock_path_, option));
        }
        struct stat held {}, named {};
        if (::fstat(fd_, &held) == 0 && ::stat(lock_path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
            held.st_dev == named.st_dev)
            return;
        ::close(fd_);
    }
}

OutputLock::~OutputLock() {
    ::unlink(lock_path_.c_str());
    ::close(fd_);
}

}  // namespace hxtube
