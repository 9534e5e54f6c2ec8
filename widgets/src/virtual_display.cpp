// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/virtual_display.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>
#include <utility>
#include <vector>

extern char** environ;  // NOLINT(readability-identifier-naming): POSIX name

namespace hf::widgets {

namespace {

constexpr const char* kNoDisplayMessage =
    "render: no X display and no Xvfb found (install xvfb, or set DISPLAY)";

std::optional<std::string> environmentDisplay() {
  const char* value = std::getenv("DISPLAY");
  if (value == nullptr || *value == '\0') return std::nullopt;
  return std::string(value);
}

/// Whether a Unix socket at `path` accepts a connection; a leading '\0' names an abstract one.
bool unixSocketAccepts(const std::string& path) {
  sockaddr_un address{};
  if (path.size() >= sizeof(address.sun_path)) return false;
  address.sun_family = AF_UNIX;
  std::memcpy(address.sun_path, path.data(), path.size());
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  const auto length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + path.size());
  const bool ok = ::connect(fd, reinterpret_cast<const sockaddr*>(&address), length) == 0;
  ::close(fd);
  return ok;
}

/// The executable `program` names: itself when it holds a '/', else the first match on PATH.
std::optional<std::filesystem::path> findExecutable(const std::string& program) {
  if (program.empty()) return std::nullopt;
  if (program.find('/') != std::string::npos) {
    if (::access(program.c_str(), X_OK) == 0) return std::filesystem::path(program);
    return std::nullopt;
  }
  const char* pathVariable = std::getenv("PATH");
  const std::string path = pathVariable != nullptr ? pathVariable : "/usr/local/bin:/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= path.size()) {
    const std::size_t end = std::min(path.find(':', begin), path.size());
    const std::string folder = end > begin ? path.substr(begin, end - begin) : ".";
    const std::filesystem::path candidate = std::filesystem::path(folder) / program;
    std::error_code error;
    if (std::filesystem::is_regular_file(candidate, error) &&
        ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    begin = end + 1;
  }
  return std::nullopt;
}

/// Waits up to `timeout` for `pid` to exit; true when it was reaped.
bool reapWithin(pid_t pid, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    int status = 0;
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid || (done < 0 && errno != EINTR)) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void terminateAndReap(pid_t pid) {
  ::kill(pid, SIGTERM);
  if (reapWithin(pid, std::chrono::milliseconds(2000))) return;
  ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
}

/// Reads what the server writes to its -displayfd pipe up to the first newline; empty on
/// timeout or when the pipe closes first (the server died).
std::string readDisplayNumber(int fd, double timeoutSeconds) {
  std::string text;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<long>(timeoutSeconds * 1000.0));
  while (text.find('\n') == std::string::npos) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return {};
    pollfd waitFor{fd, POLLIN, 0};
    const int ready = ::poll(&waitFor, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) return {};
    char buffer[64];
    const ssize_t got = ::read(fd, buffer, sizeof(buffer));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return {};
    text.append(buffer, static_cast<std::size_t>(got));
  }
  text.resize(text.find('\n'));
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return {};
  return text;
}

/// libX11, loaded at run time (VTK links it already; we do not), and the two calls we need.
struct Xlib {
  using OpenFunction = void* (*)(const char*);
  using CloseFunction = int (*)(void*);
  void* library = nullptr;
  OpenFunction open = nullptr;
  CloseFunction close = nullptr;

  /// nullopt when libX11 or its entry points cannot be loaded.
  static std::optional<Xlib> load() {
    Xlib xlib;
    xlib.library = ::dlopen("libX11.so.6", RTLD_LAZY | RTLD_LOCAL);
    if (xlib.library == nullptr) return std::nullopt;
    xlib.open = reinterpret_cast<OpenFunction>(::dlsym(xlib.library, "XOpenDisplay"));
    xlib.close = reinterpret_cast<CloseFunction>(::dlsym(xlib.library, "XCloseDisplay"));
    if (xlib.open == nullptr || xlib.close == nullptr) {
      ::dlclose(xlib.library);
      return std::nullopt;
    }
    return xlib;
  }
};

/// Whether the local socket of `display` (":N", "unix:N") accepts connections; nullopt for a
/// remote or TCP display, or a name that is not of that form.
std::optional<bool> localSocketAccepts(const std::string& display) {
  const std::size_t colon = display.rfind(':');
  if (colon == std::string::npos) return false;
  const std::string host = display.substr(0, colon);
  if (!host.empty() && host != "unix") return std::nullopt;
  const std::string rest = display.substr(colon + 1);
  const std::string number = rest.substr(0, rest.find('.'));
  if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos) return false;
  const std::string socketPath = "/tmp/.X11-unix/X" + number;
  // Xlib tries the abstract socket first on Linux, then the file.
  return unixSocketAccepts(std::string(1, '\0') + socketPath) || unixSocketAccepts(socketPath);
}

/// XOpenDisplay(display), retried every 50 ms for up to `patience` while the display's socket
/// still accepts connections (a server resetting after its last client left drops newcomers).
void* openWithRetries(const Xlib& xlib, const std::string& display,
                      std::chrono::milliseconds patience) {
  const auto deadline = std::chrono::steady_clock::now() + patience;
  while (true) {
    if (void* connection = xlib.open(display.c_str())) return connection;
    if (std::chrono::steady_clock::now() >= deadline) return nullptr;
    if (localSocketAccepts(display) == false) return nullptr;  // nothing listens: stale
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace

bool hasReachableDisplay() {
  const auto display = environmentDisplay();
  if (!display) return false;
  if (const auto xlib = Xlib::load()) {
    void* connection = openWithRetries(*xlib, *display, std::chrono::milliseconds(500));
    if (connection != nullptr) xlib->close(connection);
    ::dlclose(xlib->library);
    return connection != nullptr;
  }
  return localSocketAccepts(*display).value_or(true);  // remote or TCP display: trust it
}

Expected<XConnection> XConnection::open(std::chrono::milliseconds patience) {
  const auto display = environmentDisplay();
  if (!display) return makeError(ErrorCode::WriteFailed, "render: DISPLAY is not set");
  const auto xlib = Xlib::load();
  if (!xlib) {
    return makeError(ErrorCode::WriteFailed, "render: cannot load libX11 to open the display");
  }
  XConnection connection;
  connection.library_ = xlib->library;
  connection.closeDisplay_ = xlib->close;
  connection.display_ = openWithRetries(*xlib, *display, patience);
  if (connection.display_ == nullptr) {
    return makeError(ErrorCode::WriteFailed, "render: cannot open X display '" + *display + "'");
  }
  return connection;
}

XConnection::XConnection(XConnection&& other) noexcept
    : library_(std::exchange(other.library_, nullptr)),
      closeDisplay_(std::exchange(other.closeDisplay_, nullptr)),
      display_(std::exchange(other.display_, nullptr)) {}

XConnection& XConnection::operator=(XConnection&& other) noexcept {
  if (this != &other) {
    close();
    library_ = std::exchange(other.library_, nullptr);
    closeDisplay_ = std::exchange(other.closeDisplay_, nullptr);
    display_ = std::exchange(other.display_, nullptr);
  }
  return *this;
}

XConnection::~XConnection() { close(); }

void XConnection::close() noexcept {
  if (library_ == nullptr) return;
  if (display_ != nullptr) closeDisplay_(display_);
  ::dlclose(library_);
  library_ = nullptr;
  closeDisplay_ = nullptr;
  display_ = nullptr;
}

Expected<VirtualDisplay> VirtualDisplay::ensure(const VirtualDisplayOptions& options) {
  if (hasReachableDisplay()) {
    VirtualDisplay existing;
    existing.display_ = environmentDisplay().value_or("");
    return existing;
  }
  if (!findExecutable(options.program)) return makeError(ErrorCode::WriteFailed, kNoDisplayMessage);
  return start(options);
}

Expected<VirtualDisplay> VirtualDisplay::start(const VirtualDisplayOptions& options) {
  const auto program = findExecutable(options.program);
  if (!program) {
    return makeError(ErrorCode::WriteFailed,
                     "render: cannot start a virtual X server: '" + options.program +
                         "' not found on PATH (install xvfb)");
  }

  // The read end stays close-on-exec; the write end is the one fd the server inherits.
  int fds[2] = {-1, -1};
  if (::pipe2(fds, O_CLOEXEC) != 0 || ::fcntl(fds[1], F_SETFD, 0) != 0) {
    if (fds[0] >= 0) ::close(fds[0]);
    if (fds[1] >= 0) ::close(fds[1]);
    return makeError(ErrorCode::WriteFailed,
                     std::string("render: cannot create a pipe for Xvfb: ") + std::strerror(errno));
  }

  std::vector<std::string> arguments = {program->string(), "-displayfd", std::to_string(fds[1]),
                                        "-screen",         "0",          options.screen,
                                        "-nolisten",       "tcp",
                                        "-noreset"};
  std::vector<char*> argv;
  for (auto& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t noSignals;
  sigemptyset(&noSignals);
  posix_spawnattr_setsigmask(&attributes, &noSignals);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);

  pid_t pid = -1;
  const int spawned =
      ::posix_spawn(&pid, program->c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(fds[1]);
  if (spawned != 0) {
    ::close(fds[0]);
    return makeError(ErrorCode::WriteFailed, "render: cannot start " + program->string() + ": " +
                                                 std::strerror(spawned));
  }

  const std::string number = readDisplayNumber(fds[0], options.startTimeoutSeconds);
  ::close(fds[0]);
  if (number.empty()) {
    terminateAndReap(pid);
    return makeError(ErrorCode::WriteFailed,
                     "render: " + program->string() +
                         " did not report a display (it exited or timed out); set DISPLAY instead");
  }

  VirtualDisplay display;
  display.pid_ = pid;
  display.display_ = ":" + number;
  display.previousDisplay_ = environmentDisplay();
  ::setenv("DISPLAY", display.display_.c_str(), 1);
  return display;
}

VirtualDisplay::VirtualDisplay(VirtualDisplay&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)),
      display_(std::move(other.display_)),
      previousDisplay_(std::move(other.previousDisplay_)) {}

VirtualDisplay& VirtualDisplay::operator=(VirtualDisplay&& other) noexcept {
  if (this != &other) {
    stop();
    pid_ = std::exchange(other.pid_, -1);
    display_ = std::move(other.display_);
    previousDisplay_ = std::move(other.previousDisplay_);
  }
  return *this;
}

VirtualDisplay::~VirtualDisplay() { stop(); }

void VirtualDisplay::stop() noexcept {
  if (pid_ <= 0) return;
  if (previousDisplay_) {
    ::setenv("DISPLAY", previousDisplay_->c_str(), 1);
  } else {
    ::unsetenv("DISPLAY");
  }
  terminateAndReap(pid_);
  pid_ = -1;
}

}  // namespace hf::widgets
