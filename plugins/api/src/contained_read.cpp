// Contained reads (contained_read.h): fork, limit the child's address space, read there, send
// the scene back as project bytes through a pipe; the parent watches the clock and the pipe.

#include "polyp/plugin/contained_read.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <new>
#include <utility>

#include "polyp/anim/message.h"
#include "polyp/model/io/project_file.h"
#include "polyp/plugin/registry.h"

// Present under a sanitizer (and libFuzzer, which sets one to write the input that crashed): the
// child clears it, so a reader's death there is the child's, reported by the parent only.
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace polyp::plugin {

using anim::Error;
using anim::message;

namespace {

/// One record on the pipe: a tag, the payload's length, the payload.
enum Tag : char { kProgress = 'p', kNote = 'n', kScene = 'r', kError = 'e', kOutOfMemory = 'm' };

int childPipe = -1;  // the child's write end (for the new-handler)
constexpr double kGB = 1024.0 * 1024.0 * 1024.0;

// Under AddressSanitizer a failed allocation ends the process without a word (its allocator
// reports and exits instead of throwing), and its shadow memory fills the address space: there
// the child has no address-space limit, and the parent's watch of its size is the budget.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

bool writeAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool send(int fd, Tag tag, std::string_view payload) {
  char head[1 + sizeof(std::uint64_t)];
  head[0] = tag;
  const std::uint64_t size = payload.size();
  std::memcpy(head + 1, &size, sizeof size);
  return writeAll(fd, head, sizeof head) && writeAll(fd, payload.data(), payload.size());
}

/// The child's new-handler: says the budget was hit (a plain write, no allocation), then fails
/// the allocation as usual, so a reader that catches it and goes on still ends as "out of memory".
void outOfBudget() {
  if (childPipe >= 0) send(childPipe, kOutOfMemory, {});
  std::set_new_handler(nullptr);
  throw std::bad_alloc();
}

/// The address space a process (this one by default) holds now and how much of it is resident
/// (bytes), from /proc/…/statm; zero for one that has ended.
std::pair<double, double> memoryNow(const std::string& process = "self") {
  std::ifstream statm("/proc/" + process + "/statm");
  double pages = 0.0, resident = 0.0;
  statm >> pages >> resident;
  const auto page = static_cast<double>(::sysconf(_SC_PAGESIZE));
  return {pages * page, resident * page};
}

[[noreturn]] void runChild(int fd, const Importer& importer, const std::filesystem::path& path,
                           const ReadLimits& limits) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlives the caller
  // A crash ends the child plainly: no handler of the caller's (a crash reporter, libFuzzer's)
  // runs in its copy.
  if (__sanitizer_set_death_callback != nullptr) __sanitizer_set_death_callback(nullptr);
  for (const int signal : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT}) std::signal(signal, SIG_DFL);
  const rlimit noCore{0, 0};
  ::setrlimit(RLIMIT_CORE, &noCore);
  const double cap = memoryNow().first + limits.memoryGB * kGB;
  const rlimit memory{static_cast<rlim_t>(cap), static_cast<rlim_t>(cap)};
  if (!kSanitized) ::setrlimit(RLIMIT_AS, &memory);
  const auto cpu = static_cast<rlim_t>(limits.seconds + 5.0);  // if the clock's watcher is gone
  const rlimit time{cpu, cpu};
  ::setrlimit(RLIMIT_CPU, &time);
  childPipe = fd;
  std::set_new_handler(outOfBudget);
  try {
    double last = -1.0;
    std::vector<std::string> notes;
    const anim::Scene scene = importer.read(path, notes, [&](double fraction, const char* stage) {
      if (fraction - last >= 0.005 || fraction >= 1.0) {
        last = fraction;
        std::string payload(sizeof fraction, '\0');
        std::memcpy(payload.data(), &fraction, sizeof fraction);
        send(fd, kProgress, payload + (stage ? stage : ""));
      }
      return true;
    });
    for (const auto& n : notes) send(fd, kNote, n);
    send(fd, kScene, model::serializeProject(scene));
  } catch (const std::bad_alloc&) {
    send(fd, kOutOfMemory, {});
  } catch (const std::exception& e) {
    send(fd, kError, e.what());
  } catch (...) {
    send(fd, kError, "the reader failed with an unknown exception");
  }
  ::close(fd);
  ::_exit(0);  // no destructors or atexit handlers of the parent's copy
}

}  // namespace

anim::Scene readContained(const Importer& importer, const std::filesystem::path& path,
                          std::vector<std::string>& notes, const model::Progress& progress,
                          const ReadLimits& limits) {
  if (!(limits.memoryGB > 0.0) || !(limits.seconds > 0.0))
    throw Error("the import limits must be positive (memory in GB, time in seconds)");
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw Error(message("cannot start the reader: ", std::strerror(errno)));
  const auto [spaceBefore, residentBefore] = memoryNow();
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw Error(message("cannot start the reader: ", std::strerror(errno)));
  }
  if (child == 0) {
    ::close(fds[0]);
    runChild(fds[1], importer, path, limits);
  }
  ::close(fds[1]);
  const auto stop = [&] {
    ::kill(child, SIGKILL);
    ::close(fds[0]);
    while (::waitpid(child, nullptr, 0) < 0 && errno == EINTR) {
    }
  };
  const std::string memoryLimit =
      message(path.string(), ": refused: reading it needed more than the memory limit of ", limits.memoryGB,
              " GB (a damaged or hostile file?)");
  const std::string timeLimit =
      message(path.string(), ": refused: reading it took longer than the time limit of ", limits.seconds,
              " s (a damaged or hostile file?)");
  const auto start = std::chrono::steady_clock::now();
  std::string buffer, scene, error, stage = "reading";
  std::vector<std::string> said;
  bool outOfMemory = false, done = false;
  double fraction = 0.0;
  while (!done) {
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, 50);
    if (ready > 0) {
      char chunk[65536];
      const ssize_t n = ::read(fds[0], chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        done = true;  // the child closed the pipe: finished or dead
      } else {
        buffer.append(chunk, static_cast<std::size_t>(n));
      }
    }
    // Whole records off the front of the buffer.
    constexpr std::size_t kHead = 1 + sizeof(std::uint64_t);
    std::size_t at = 0;
    while (buffer.size() - at >= kHead) {
      std::uint64_t size = 0;
      std::memcpy(&size, buffer.data() + at + 1, sizeof size);
      if (buffer.size() - at - kHead < size) break;
      const std::string_view payload(buffer.data() + at + kHead, size);
      switch (buffer[at]) {
        case kProgress:
          if (payload.size() >= sizeof fraction) {
            std::memcpy(&fraction, payload.data(), sizeof fraction);
            stage = std::string(payload.substr(sizeof fraction));
          }
          break;
        case kNote:
          said.emplace_back(payload);
          break;
        case kScene:
          scene = std::string(payload);
          break;
        case kError:
          error = std::string(payload);
          break;
        case kOutOfMemory:
          outOfMemory = true;
          break;
        default:
          break;
      }
      at += kHead + size;
    }
    buffer.erase(0, at);
    if (done) break;
    if (progress && !progress(fraction, stage.c_str())) {
      stop();
      throw model::Cancelled();
    }
    // The child's size, watched: past the budget it is stopped (the address-space limit stops it
    // first, except under a sanitizer).
    if (memoryNow(std::to_string(child)).first - spaceBefore > limits.memoryGB * kGB) {
      stop();
      throw Error(memoryLimit);
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > limits.seconds) {
      stop();
      throw Error(timeLimit);
    }
  }
  ::close(fds[0]);
  int status = 0;
  rusage usage{};
  while (::wait4(child, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  // A reader in C that dies of a failed allocation (or a sanitizer's allocator, which ends the
  // process instead of throwing) leaves no word: its peak memory near the budget tells.
  const double grew = static_cast<double>(usage.ru_maxrss) * 1024.0 - residentBefore;
  outOfMemory = outOfMemory || (scene.empty() && grew >= 0.75 * limits.memoryGB * kGB);

  if (outOfMemory) throw Error(memoryLimit);
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    if (signal == SIGXCPU) throw Error(timeLimit);
    if (signal == SIGKILL) throw Error(memoryLimit);  // the system's out-of-memory killer
    throw Error(message(path.string(), ": the reader crashed on it (", ::strsignal(signal),
                        "): the file is damaged or in a form the reader does not handle"));
  }
  if (!error.empty()) throw Error(error);
  if (scene.empty())
    throw Error(message(path.string(), ": the reader ended without a result (exit status ",
                        WIFEXITED(status) ? WEXITSTATUS(status) : -1, ")"));
  notes.insert(notes.end(), said.begin(), said.end());
  return model::parseProject(scene);
}

anim::Scene readScene(const std::filesystem::path& path, std::vector<std::string>& notes,
                      const model::Progress& progress, const ReadLimits& limits) {
  const Importer& importer = importerFor(path);
  if (Registry::instance().readsInProcess(&importer)) return importer.read(path, notes, progress);
  return readContained(importer, path, notes, progress, limits);
}

}  // namespace polyp::plugin
