// A rawlog's bytes (decompressed when gzip) and the guarded parse: MRPT's deserializers run
// first in a forked child with a capped address space (rawlog.cpp reads the entries).
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <csignal>
#include <fstream>
#include <iterator>

#include "detail/require.hpp"
#include "io/rawlog_walk.hpp"

namespace gtsom_nav::rawlog {

using detail::fail;

// The whole file, decompressed when it is gzip (MRPT's rawlogs usually are). `gzip_error`:
// the compressed stream broke off (CRC or stream error) after the bytes returned.
std::vector<unsigned char> read_bytes(const std::string& path, bool& gzip_error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, ": cannot open the file");
  std::vector<unsigned char> raw((std::istreambuf_iterator<char>(in)),
                                 std::istreambuf_iterator<char>());
  gzip_error = false;
  if (raw.size() < 2 || raw[0] != 0x1f || raw[1] != 0x8b) return raw;  // not gzip: as is
  // zlib directly (MRPT's CFileGZInputStream took a minute on some corrupt streams).
  z_stream z{};
  if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) fail(path, ": zlib failed to initialize");
  std::vector<unsigned char> out;
  unsigned char chunk[1 << 16];
  z.next_in = raw.data();
  z.avail_in = static_cast<uInt>(raw.size());
  int rc = Z_OK;
  while (rc != Z_STREAM_END) {
    z.next_out = chunk;
    z.avail_out = sizeof chunk;
    rc = inflate(&z, Z_NO_FLUSH);
    out.insert(out.end(), chunk, chunk + (sizeof chunk - z.avail_out));
    if (rc == Z_STREAM_END && z.avail_in > 0) {  // concatenated gzip members
      if (inflateReset(&z) != Z_OK) break;
      rc = Z_OK;
      continue;
    }
    if (rc != Z_OK && rc != Z_STREAM_END) {
      gzip_error = true;  // a CRC or stream error, or the data ends mid-stream
      break;
    }
    if (rc == Z_OK && z.avail_in == 0 && z.avail_out != 0) {
      gzip_error = true;  // truncated
      break;
    }
  }
  inflateEnd(&z);
  return out;
}

// MRPT's deserializers trust the sizes they read: a corrupt ray count makes
// CObservation2DRangeScan allocate gigabytes (the OOM killer ends the process) or, when the
// allocation fails, write through a null pointer (MRPT's aligned allocator does not throw);
// a corrupt action count makes CActionCollection allocate for a minute. So `work` runs first
// in a forked child whose address space is capped: its progress and any exception's message
// come back through a pipe. The parent runs `work` itself only when the child finished;
// otherwise it throws the child's message, or, when the child died, names the entry it was
// reading, and never runs the input that would kill it.
Guarded run_guarded(const std::function<void(const Report&)>& work, std::size_t input_bytes,
                    std::uint64_t& entry, std::uint64_t& offset, std::string& message) {
  entry = offset = 0;
  message.clear();
  int fds[2];
  if (pipe(fds) != 0) return Guarded::finished;  // no pipe: no guard
  std::uint64_t vm_pages = 0;
  {
    std::ifstream statm("/proc/self/statm");
    statm >> vm_pages;
  }
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return Guarded::finished;
  }
  if (pid == 0) {  // the child: parse, report, never return
    close(fds[0]);
    const auto page = static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
    const std::uint64_t budget =
        vm_pages * page + (std::uint64_t{128} << 20) + 16 * static_cast<std::uint64_t>(input_bytes);
    const rlimit cap{budget, budget};
    setrlimit(RLIMIT_AS, &cap);
    auto send = [&](const void* data, std::size_t n) {
      const auto* p = static_cast<const char*>(data);
      while (n > 0) {
        const ssize_t w = write(fds[1], p, n);
        if (w <= 0) return;
        p += w;
        n -= static_cast<std::size_t>(w);
      }
    };
    const Report report = [&](std::uint64_t i, std::uint64_t off) {
      const std::uint64_t rec[3] = {1, i, off};
      send(rec, sizeof rec);
    };
    try {
      work(report);
    } catch (const std::exception& e) {
      const std::string what = e.what();
      const std::uint64_t rec[3] = {2, what.size(), 0};
      send(rec, sizeof rec);
      send(what.data(), what.size());
      _exit(3);
    } catch (...) {
      _exit(4);
    }
    _exit(0);
  }
  close(fds[1]);
  // A child silent for a minute (stuck on an allocation, or on a lock another thread held
  // at the fork) is killed: the input counts as one that would have crashed the parse.
  bool stalled = false;
  auto receive = [&](void* data, std::size_t n) {
    auto* p = static_cast<char*>(data);
    while (n > 0) {
      pollfd pfd{fds[0], POLLIN, 0};
      if (poll(&pfd, 1, 60000) == 0) {
        stalled = true;
        kill(pid, SIGKILL);
        return false;
      }
      const ssize_t r = read(fds[0], p, n);
      if (r <= 0) return false;
      p += r;
      n -= static_cast<std::size_t>(r);
    }
    return true;
  };
  std::uint64_t rec[3];
  while (receive(rec, sizeof rec)) {
    if (rec[0] == 1) {
      entry = rec[1];
      offset = rec[2];
    } else if (rec[0] == 2 && rec[1] < (std::uint64_t{1} << 20)) {
      message.resize(rec[1]);
      if (!receive(message.data(), message.size())) message.clear();
    }
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (stalled) return Guarded::died;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return Guarded::finished;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 3) return Guarded::threw;
  return Guarded::died;
}

}  // namespace gtsom_nav::rawlog
