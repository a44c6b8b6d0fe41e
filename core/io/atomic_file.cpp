#include "core/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>

namespace motex {

namespace {

namespace fs = std::filesystem;

std::string errno_text() { return std::strerror(errno); }

bool write_all(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        bytes.remove_prefix(static_cast<size_t>(n));
    }
    return true;
}

// Temporary files are named ".NAME.tmp-PID-XXXXXX" so that one left by a killed writer can be
// told from one that a live process is still writing.
constexpr std::string_view kTempTag = ".tmp-";

std::string temp_prefix(const fs::path& target) { return "." + target.filename().string() + std::string(kTempTag); }

// The writer's pid in a temp file name after `prefix`, or 0 when the name is not one of ours.
pid_t temp_owner(const std::string& name, const std::string& prefix) {
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return 0;
    long pid = 0;
    size_t i = prefix.size();
    for (; i < name.size() && name[i] >= '0' && name[i] <= '9' && pid < 1'000'000'000L; ++i)
        pid = pid * 10 + (name[i] - '0');
    if (i == prefix.size() || i >= name.size() || name[i] != '-') return 0;
    return static_cast<pid_t>(pid);
}

bool process_is_gone(pid_t pid) { return ::kill(pid, 0) != 0 && errno == ESRCH; }

// Removes the temp files of `target` that writers killed mid-save left behind. A process can
// only leave one when it dies, so this runs once per process and folder: the first save
// cleans up after every earlier crash, later saves cost no folder scan.
void remove_stale_temps_once(const fs::path& folder, const fs::path& target) {
    static std::mutex mutex;
    static std::set<std::string> cleaned;  // "folder/name" already cleaned by this process
    const std::string key = (folder / target.filename()).string();
    {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!cleaned.insert(key).second) return;
    }
    const std::string prefix = temp_prefix(target);
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const pid_t owner = temp_owner(name, prefix);
        if (owner > 0 && owner != ::getpid() && process_is_gone(owner)) ::unlink(it->path().c_str());
    }
}

}  // namespace

Status write_file_atomic(const std::string& path, std::string_view bytes) {
    const fs::path target(path);
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    remove_stale_temps_once(folder, target);
    std::string temp = (folder / (temp_prefix(target) + std::to_string(::getpid()) + "-XXXXXX")).string();
    const int fd = ::mkstemp(temp.data());
    if (fd < 0) return make_error(path, "cannot create a temporary file beside it: " + errno_text());
    ::fchmod(fd, 0644);
    // The data must be on disk before the rename makes it the file: otherwise a power cut
    // could leave the new name pointing at an empty or partial file.
    const bool written = write_all(fd, bytes) && ::fsync(fd) == 0;
    const std::string write_error = written ? std::string() : errno_text();
    ::close(fd);
    if (!written) {
        ::unlink(temp.c_str());
        return make_error(path, "cannot write: " + write_error);
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) {
        const std::string why = errno_text();
        ::unlink(temp.c_str());
        return make_error(path, "cannot replace the file: " + why);
    }
    // Make the rename itself durable.
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
    return Ok{};
}

}  // namespace motex
