// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "hf/expected.h"

namespace hf::widgets {

// === Options

/// \brief How a virtual X server is started.
struct VirtualDisplayOptions {
  std::string program = "Xvfb";         ///< looked up on PATH unless it contains a '/'
  std::string screen = "1920x1080x24";  ///< Xvfb's `-screen 0` geometry and depth
  double startTimeoutSeconds = 10.0;    ///< how long to wait for the server to report ready
};

// === Display queries

/// \brief Whether the X display named by the DISPLAY environment variable accepts connections.
///
/// Asks Xlib (XOpenDisplay, through a libX11 loaded at run time) so a stale or unauthorised
/// DISPLAY is detected before VTK opens it, since VTK aborts the process when that fails. When
/// libX11 cannot be loaded, local displays (":N", "unix:N") are probed by connecting to their
/// socket and remote ones are trusted. False when DISPLAY is unset or empty.
bool hasReachableDisplay();

// === Connection

/// \brief An open Xlib connection (a `Display*`) to the display DISPLAY names, closed on
/// destruction.
///
/// Hand `handle()` to a VTK render window (`SetDisplayId`) before its first render so VTK never
/// opens the display itself: VTK aborts the process when XOpenDisplay fails. An X server started
/// without `-noreset` (xvfb-run's default) resets when its last client leaves and drops clients
/// that connect meanwhile, so `open` retries while the display's socket accepts connections.
/// Destroy every window using the handle before the connection.
class XConnection {
 public:
  /// \brief Connects to DISPLAY, retrying for up to `patience` while the server is reachable.
  /// \returns an error (ErrorCode::WriteFailed) naming the display when it cannot be opened.
  static Expected<XConnection> open(
      std::chrono::milliseconds patience = std::chrono::milliseconds(2000));

  XConnection(const XConnection&) = delete;
  XConnection& operator=(const XConnection&) = delete;
  XConnection(XConnection&& other) noexcept;
  XConnection& operator=(XConnection&& other) noexcept;
  ~XConnection();

  /// \brief The Xlib `Display*`, for `vtkRenderWindow::SetDisplayId`.
  void* handle() const noexcept { return display_; }

 private:
  XConnection() = default;
  void close() noexcept;

  void* library_ = nullptr;  ///< libX11, loaded at run time
  int (*closeDisplay_)(void*) = nullptr;  ///< its XCloseDisplay
  void* display_ = nullptr;
};

// === Virtual display

/// \brief RAII owner of an X display for offscreen VTK rendering.
///
/// `ensure()` keeps a reachable DISPLAY as it is; otherwise it starts `Xvfb -displayfd <fd>
/// -screen 0 <screen> -nolisten tcp -noreset` as a child process, reads the display number it picked from
/// the pipe, and sets DISPLAY=":N" for this process. The destructor restores the previous DISPLAY
/// and terminates and reaps the server (SIGTERM, then SIGKILL after a grace period).
///
/// DISPLAY is process-wide state: create at most one at a time, on one thread, and destroy every
/// X client (render window) before the VirtualDisplay that served it.
class VirtualDisplay {
 public:
  /// \brief Uses the current DISPLAY when reachable, else starts a virtual X server.
  /// \returns an error (ErrorCode::WriteFailed) when no display is reachable and the server
  ///   cannot be found or started ("render: no X display and no Xvfb found ...").
  static Expected<VirtualDisplay> ensure(const VirtualDisplayOptions& options = {});

  /// \brief Starts a virtual X server even when DISPLAY is set, and points DISPLAY at it.
  /// \returns an error when the server cannot be found or does not report ready in time.
  static Expected<VirtualDisplay> start(const VirtualDisplayOptions& options = {});

  VirtualDisplay(const VirtualDisplay&) = delete;
  VirtualDisplay& operator=(const VirtualDisplay&) = delete;
  VirtualDisplay(VirtualDisplay&& other) noexcept;
  VirtualDisplay& operator=(VirtualDisplay&& other) noexcept;
  ~VirtualDisplay();

  /// \brief Whether this object started (and will stop) a server.
  bool ownsServer() const noexcept { return pid_ > 0; }
  /// \brief The display in use, such as ":1".
  const std::string& display() const noexcept { return display_; }

 private:
  VirtualDisplay() = default;
  void stop() noexcept;

  int pid_ = -1;
  std::string display_;
  std::optional<std::string> previousDisplay_;  ///< DISPLAY before start(); nullopt: unset
};

}  // namespace hf::widgets
