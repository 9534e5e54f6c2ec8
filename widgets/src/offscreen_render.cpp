// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/offscreen_render.h"

#include <unistd.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <system_error>

#include "hf/widgets/hair_scene.h"
#include "hf/widgets/virtual_display.h"

namespace hf::widgets {

namespace {

constexpr int kMaxImageSide = 16384;
// Mesa (Xvfb's GLX) renders multisampled offscreen framebuffers black, so VTK's MSAA stays off;
// instead the scene is drawn at kSupersample times the size and box-filtered down, on top of
// the renderer's FXAA. Strands are thin lines, and this is what makes them read as hair.
constexpr int kSupersample = 2;
constexpr int kMaxSupersampledSide = 4096;

/// Collects the text of every ErrorEvent raised by the objects it observes; while attached, VTK
/// hands errors to it instead of printing them.
class ErrorCollector {
 public:
  ErrorCollector() {
    command_->SetClientData(this);
    command_->SetCallback(&ErrorCollector::onError);
  }
  void watch(vtkObject* object) { object->AddObserver(vtkCommand::ErrorEvent, command_); }
  bool failed() const { return !first_.empty(); }
  const std::string& first() const { return first_; }

 private:
  static void onError(vtkObject* /*caller*/, unsigned long /*event*/, void* clientData,
                      void* callData) {
    auto* self = static_cast<ErrorCollector*>(clientData);
    if (!self->first_.empty()) return;
    const char* text = static_cast<const char*>(callData);
    self->first_ = conciseMessage(text != nullptr ? text : "");
  }

  /// VTK's error text reads "ERROR: In <file>, line <n>\n<class> (<address>): <message>\n";
  /// keep only <message>.
  static std::string conciseMessage(std::string text) {
    const auto newline = text.find('\n');
    if (text.rfind("ERROR: In ", 0) == 0 && newline != std::string::npos) {
      text.erase(0, newline + 1);
    }
    if (const auto colon = text.find("): "); colon != std::string::npos) text.erase(0, colon + 3);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text.empty() ? "unknown VTK error" : text;
  }

  vtkSmartPointer<vtkCallbackCommand> command_ = vtkSmartPointer<vtkCallbackCommand>::New();
  std::string first_;
};

Unexpected writeFailed(const std::string& message) {
  return makeError(ErrorCode::WriteFailed, "render: " + message);
}

/// The mean of each `factor` x `factor` block of an RGB image: a box-filtered reduction.
vtkSmartPointer<vtkImageData> shrinkRgb(vtkImageData* image, int factor) {
  int dims[3];
  image->GetDimensions(dims);
  const auto inWidth = static_cast<std::size_t>(dims[0]);
  const auto f = static_cast<std::size_t>(factor);
  const auto width = inWidth / f;
  const auto height = static_cast<std::size_t>(dims[1]) / f;
  auto result = vtkSmartPointer<vtkImageData>::New();
  result->SetDimensions(static_cast<int>(width), static_cast<int>(height), 1);
  result->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  const auto* in = static_cast<const unsigned char*>(image->GetScalarPointer());
  auto* out = static_cast<unsigned char*>(result->GetScalarPointer());
  const std::size_t samples = f * f;
  for (std::size_t y = 0; y < height; ++y) {
    for (std::size_t x = 0; x < width; ++x) {
      for (std::size_t c = 0; c < 3; ++c) {
        std::size_t sum = 0;
        for (std::size_t dy = 0; dy < f; ++dy) {
          const std::size_t row = (y * f + dy) * inWidth;
          for (std::size_t dx = 0; dx < f; ++dx) sum += in[3 * (row + x * f + dx) + c];
        }
        out[3 * (y * width + x) + c] = static_cast<unsigned char>((sum + samples / 2) / samples);
      }
    }
  }
  return result;
}

/// Renders into `temporary` through the open X connection `display`; every VTK object is
/// released on return, before the caller closes the connection and lets go of the display.
Expected<void> renderToFile(const PipelineResult& result, const std::string& view, int width,
                            int height, void* display, const std::filesystem::path& temporary,
                            const std::filesystem::path& target) {
  const int factor =
      std::max(width, height) * kSupersample <= kMaxSupersampledSide ? kSupersample : 1;
  ErrorCollector errors;
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  if (!window) return writeFailed("VTK has no render window (OpenGL2 module not initialised)");
  errors.watch(window);
  window->SetDisplayId(display);  // VTK would abort the process if it failed to open one itself
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width * factor, height * factor);

  HairSceneStyle style;
  style.memberLineWidth *= factor;
  HairScene scene(style);
  errors.watch(scene.renderer());
  scene.addToWindow(window);
  scene.setResult(result);
  if (auto framed = scene.setView(view); !framed) return Unexpected{framed.error()};

  window->Render();
  if (errors.failed()) {
    window->Finalize();
    return writeFailed("rendering failed: " + errors.first());
  }

  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  errors.watch(grab);
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  if (errors.failed()) {
    window->Finalize();
    return writeFailed("cannot read the rendered image: " + errors.first());
  }
  vtkSmartPointer<vtkImageData> image = grab->GetOutput();
  if (factor > 1) image = shrinkRgb(image, factor);

  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  errors.watch(writer);
  writer->SetFileName(temporary.c_str());
  writer->SetInputData(image);
  writer->Write();
  window->Finalize();
  if (errors.failed()) {
    return writeFailed("cannot write " + target.string() + ": " + errors.first());
  }
  if (writer->GetErrorCode() != 0) return writeFailed("cannot write " + target.string());
  return {};
}

}  // namespace

Expected<void> renderResultToPng(const PipelineResult& result, const std::string& view, int width,
                                 int height, const std::filesystem::path& png) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
    return makeError(ErrorCode::BadParameter,
                     "render: image size must be within 1..16384 pixels, got " +
                         std::to_string(width) + "x" + std::to_string(height));
  }
  if (view != "front" && view != "side" && view != "back" && view != "top") {
    return makeError(ErrorCode::BadParameter,
                     "render: view must be front, side, back or top, got '" + view + "'");
  }
  if (png.filename().empty()) return writeFailed("no file name in '" + png.string() + "'");
  const std::filesystem::path folder = png.has_parent_path() ? png.parent_path() : ".";
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    return writeFailed("folder '" + folder.string() + "' does not exist");
  }

  auto display = VirtualDisplay::ensure();
  if (!display) return Unexpected{display.error()};
  auto connection = XConnection::open();
  if (!connection) return Unexpected{connection.error()};

  const std::filesystem::path temporary =
      folder / ("." + png.filename().string() + ".tmp" + std::to_string(::getpid()) + ".png");
  auto rendered = renderToFile(result, view, width, height, connection->handle(), temporary, png);
  if (!rendered) {
    std::filesystem::remove(temporary, error);
    return rendered;
  }
  std::filesystem::rename(temporary, png, error);
  if (error) {
    const std::string reason = error.message();
    std::filesystem::remove(temporary, error);
    return writeFailed("cannot write " + png.string() + ": " + reason);
  }
  return {};
}

}  // namespace hf::widgets
