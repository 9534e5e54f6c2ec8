// SPDX-License-Identifier: GPL-3.0-or-later
// Offscreen rendering needs an X display; when DISPLAY is unset the code under test starts its
// own Xvfb. Tests that render skip cleanly when neither is available.
#include "hf/widgets/offscreen_render.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "hf/widgets/virtual_display.h"
#include "widgets/tiny_result.h"

namespace {

namespace fs = std::filesystem;

/// A fresh folder under the system temp dir, removed with everything in it at scope exit.
class TempFolder {
 public:
  TempFolder() {
    path_ = fs::temp_directory_path() /
            ("hf_widgets_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++));
    fs::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code error;
    fs::remove_all(path_, error);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  fs::path path_;
};

/// Sets or unsets DISPLAY for one scope and restores it afterwards.
class DisplayOverride {
 public:
  explicit DisplayOverride(const std::optional<std::string>& value) {
    if (const char* old = std::getenv("DISPLAY")) previous_ = old;
    if (value) {
      ::setenv("DISPLAY", value->c_str(), 1);
    } else {
      ::unsetenv("DISPLAY");
    }
  }
  ~DisplayOverride() {
    if (previous_) {
      ::setenv("DISPLAY", previous_->c_str(), 1);
    } else {
      ::unsetenv("DISPLAY");
    }
  }
  DisplayOverride(const DisplayOverride&) = delete;
  DisplayOverride& operator=(const DisplayOverride&) = delete;

 private:
  std::optional<std::string> previous_;
};

bool canRender() {
  if (hf::widgets::hasReachableDisplay()) return true;
  const char* path = std::getenv("PATH");
  const std::string folders = path != nullptr ? path : "/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= folders.size()) {
    const std::size_t end = std::min(folders.find(':', begin), folders.size());
    if (::access((fs::path(folders.substr(begin, end - begin)) / "Xvfb").c_str(), X_OK) == 0) {
      return true;
    }
    begin = end + 1;
  }
  return false;
}

#define HF_SKIP_WITHOUT_DISPLAY()                                          \
  do {                                                                     \
    if (!canRender()) GTEST_SKIP() << "no X display and no Xvfb on PATH"; \
  } while (false)

hf::Expected<void> renderTiny(const std::string& view, int width, int height, const fs::path& png) {
  return hf::widgets::renderResultToPng(hf::test::tinyResult(), view, width, height, png);
}

}  // namespace

TEST(OffscreenRender, WritesPngOfRequestedSizeThatIsNotFlat) {
  HF_SKIP_WITHOUT_DISPLAY();
  TempFolder folder;
  const fs::path png = folder.path() / "tiny.png";
  const auto rendered = renderTiny("side", 160, 120, png);
  ASSERT_TRUE(rendered.has_value()) << rendered.error().message;
  ASSERT_TRUE(fs::is_regular_file(png));
  // Only the PNG is left: the temporary file was renamed over it.
  EXPECT_EQ(std::distance(fs::directory_iterator(folder.path()), fs::directory_iterator()), 1);

  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  ASSERT_NE(reader->CanReadFile(png.c_str()), 0);
  reader->SetFileName(png.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 160);
  EXPECT_EQ(dims[1], 120);
  ASSERT_GE(image->GetNumberOfScalarComponents(), 3);

  std::set<int> colours;
  for (int y = 0; y < dims[1]; y += 2) {
    for (int x = 0; x < dims[0]; x += 2) {
      const auto* rgb = static_cast<const unsigned char*>(image->GetScalarPointer(x, y, 0));
      colours.insert((rgb[0] << 16) | (rgb[1] << 8) | rgb[2]);
    }
  }
  EXPECT_GT(colours.size(), 50u);  // head shading, hair and curves over a gradient
}

TEST(OffscreenRender, ReplacesAnExistingFile) {
  HF_SKIP_WITHOUT_DISPLAY();
  TempFolder folder;
  const fs::path png = folder.path() / "again.png";
  ASSERT_TRUE(renderTiny("top", 64, 48, png).has_value());
  const auto first = fs::file_size(png);
  ASSERT_TRUE(renderTiny("front", 96, 64, png).has_value());
  EXPECT_NE(fs::file_size(png), first);
}

TEST(OffscreenRender, UnknownViewIsBadParameter) {
  TempFolder folder;
  const auto rendered = renderTiny("sideways", 64, 48, folder.path() / "x.png");
  ASSERT_FALSE(rendered.has_value());
  EXPECT_EQ(rendered.error().code, hf::ErrorCode::BadParameter);
  EXPECT_FALSE(fs::exists(folder.path() / "x.png"));
}

TEST(OffscreenRender, BadSizeIsBadParameter) {
  TempFolder folder;
  const auto rendered = renderTiny("front", 0, 48, folder.path() / "x.png");
  ASSERT_FALSE(rendered.has_value());
  EXPECT_EQ(rendered.error().code, hf::ErrorCode::BadParameter);
}

TEST(OffscreenRender, MissingFolderIsWriteFailed) {
  TempFolder folder;
  const auto rendered = renderTiny("front", 64, 48, folder.path() / "no" / "such" / "x.png");
  ASSERT_FALSE(rendered.has_value());
  EXPECT_EQ(rendered.error().code, hf::ErrorCode::WriteFailed);
  EXPECT_NE(rendered.error().message.find("does not exist"), std::string::npos);
}

TEST(VirtualDisplay, NoDisplayAndNoServerGivesTheDocumentedError) {
  const DisplayOverride noDisplay(std::nullopt);
  EXPECT_FALSE(hf::widgets::hasReachableDisplay());
  const auto display = hf::widgets::VirtualDisplay::ensure({.program = "hf-no-such-xvfb"});
  ASSERT_FALSE(display.has_value());
  EXPECT_EQ(display.error().code, hf::ErrorCode::WriteFailed);
  EXPECT_EQ(display.error().message,
            "render: no X display and no Xvfb found (install xvfb, or set DISPLAY)");
}

TEST(VirtualDisplay, StaleDisplayIsNotReachable) {
  const DisplayOverride stale(std::string(":9731"));
  EXPECT_FALSE(hf::widgets::hasReachableDisplay());
}

TEST(VirtualDisplay, StartsServesAndStopsXvfb) {
  const DisplayOverride noDisplay(std::nullopt);
  if (!canRender()) GTEST_SKIP() << "no Xvfb on PATH";
  std::string served;
  {
    auto display = hf::widgets::VirtualDisplay::ensure();
    ASSERT_TRUE(display.has_value()) << display.error().message;
    EXPECT_TRUE(display->ownsServer());
    served = display->display();
    ASSERT_FALSE(served.empty());
    const char* now = std::getenv("DISPLAY");
    ASSERT_NE(now, nullptr);
    EXPECT_EQ(served, now);
    EXPECT_TRUE(hf::widgets::hasReachableDisplay());
  }
  EXPECT_EQ(std::getenv("DISPLAY"), nullptr);  // restored to unset
  const DisplayOverride gone(served);
  EXPECT_FALSE(hf::widgets::hasReachableDisplay());  // the server was stopped
}

TEST(VirtualDisplay, KeepsAReachableDisplay) {
  const DisplayOverride noDisplay(std::nullopt);
  if (!canRender()) GTEST_SKIP() << "no Xvfb on PATH";
  auto server = hf::widgets::VirtualDisplay::start();
  ASSERT_TRUE(server.has_value()) << server.error().message;
  auto reused = hf::widgets::VirtualDisplay::ensure();
  ASSERT_TRUE(reused.has_value());
  EXPECT_FALSE(reused->ownsServer());
  EXPECT_EQ(reused->display(), server->display());
}

/// Two processes connecting and disconnecting in turn to a server that resets whenever its last
/// client leaves (what xvfb-run starts): a client arriving during the reset is dropped, and
/// VTK aborts on that. XConnection retries, so every open succeeds.
TEST(XConnection, OpensThroughTheResetsOfAServerStartedWithoutNoreset) {
  const DisplayOverride noDisplay(std::nullopt);
  if (!canRender()) GTEST_SKIP() << "no Xvfb on PATH";
  TempFolder folder;
  const fs::path wrapper = folder.path() / "xvfb-that-resets";
  {
    std::ofstream script(wrapper);
    script << "#!/bin/sh\n"
              "for a; do shift; [ \"$a\" = -noreset ] || set -- \"$@\" \"$a\"; done\n"
              "exec Xvfb \"$@\"\n";
  }
  fs::permissions(wrapper, fs::perms::owner_all);
  auto server = hf::widgets::VirtualDisplay::start({.program = wrapper.string()});
  ASSERT_TRUE(server.has_value()) << server.error().message;

  constexpr int kClients = 2;
  constexpr int kOpens = 40;
  std::vector<pid_t> children;
  for (int c = 0; c < kClients; ++c) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      int failures = 0;
      for (int i = 0; i < kOpens; ++i) {
        if (!hf::widgets::XConnection::open()) ++failures;
      }
      ::_exit(std::min(failures, 100));
    }
    children.push_back(child);
  }
  for (const pid_t child : children) {
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "opens that failed in one client";
  }
}

TEST(XConnection, NoDisplayOrAStaleOneIsAnErrorNamingIt) {
  {
    const DisplayOverride noDisplay(std::nullopt);
    const auto connection = hf::widgets::XConnection::open();
    ASSERT_FALSE(connection.has_value());
    EXPECT_EQ(connection.error().message, "render: DISPLAY is not set");
  }
  const DisplayOverride stale(std::string(":9731"));
  const auto connection = hf::widgets::XConnection::open();
  ASSERT_FALSE(connection.has_value());
  EXPECT_EQ(connection.error().code, hf::ErrorCode::WriteFailed);
  EXPECT_EQ(connection.error().message, "render: cannot open X display ':9731'");
}
