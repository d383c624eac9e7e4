// An advisory lock (flock) on an output path for a writer's life: two sweeps onto one --out
// would interleave their snapshots and journals. The lock is a sibling file PATH.lock, since
// the output itself is replaced by rename at every snapshot (a lock on it would stay with the
// old inode).
#pragma once

#include <string>

namespace hxtube {

class OutputLock {
public:
    // Throws ConfigError (naming `option`) if another process holds the lock.
    OutputLock(const std::string& path, const std::string& option);
    ~OutputLock();
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;

private:
    std::string lock_path_;
    int fd_ = -1;
};

}  // namespace hxtube
