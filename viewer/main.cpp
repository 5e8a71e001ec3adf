// meshview IN [-output_image IMG] [-output_mesh OUT] [-exit_immediately] [-keys LETTERS] [-v]
// (-keys and -image_size are ours, beyond the spec: -keys presses keys before the first frame, so
// images can show edges, curvature, normals... without a person; -image_size N makes the image
// N x N instead of 800 x 800, e.g. for small pictures in a README.)
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "approx/common/errors.h"
#include "approx/io/file_access.h"
#include "approx/io/mesh_io.h"
#include "cli/memory_policy.h"
#include "cli/pipeline.h"
#include "cli/version.h"
#include "viewer/controls.h"
#include "viewer/image_file.h"
#include "viewer/panel.h"
#include "viewer/renderer.h"
#include "viewer/session.h"
#include "viewer/window.h"

namespace {
using namespace meshpro;
using namespace meshpro::viewer;

constexpr int kWindowSize = 800;

const char* const kUsage =
    "usage: meshview IN [-output_image IMG] [-output_mesh OUT] [-exit_immediately] [-keys LETTERS]\n"
    "                [-image_size N] [-v]\n"
    "  IN                 a mesh (.off .ray .obj .ply .stl) or an image read as a height field\n"
    "  -output_image IMG  write what the window shows to IMG (.png .jpg .ppm) on exit\n"
    "  -output_mesh OUT   write the working mesh to OUT on exit (and the panel's save path)\n"
    "  -exit_immediately  open no window loop: write the outputs and exit (no person needed)\n"
    "  -keys LETTERS      press these keys before the first frame, e.g. -keys EC\n"
    "  -image_size N      the image is N x N pixels (16 to 8192; default 800)\n"
    "  -v                 timing of reading, operations and drawing on standard error\n"
    "  -help              print this and exit\n"
    "  -version           print the version and the commit built, and exit\n"
    "keys:\n"
    "  F faces   S smooth/flat shading   A sharp-edge angle (30, 45, 60, 90 degrees, off)\n"
    "  E edges   V vertices   I vertex ids   N normals   C curvature   B bounding box\n"
    "  P show the pick   space pick the face under the cursor   F1 screenshot (imageN.png)\n"
    "  Q or Esc quit\n"
    "mouse:\n"
    "  left drag rotate   shift+left or middle drag zoom   ctrl+left drag pan   wheel zoom\n"
    "  right button: the operations menu (every meshpro operation, and undo)\n";

struct Arguments {
  std::string input, output_image, output_mesh;
  std::string keys;      // pressed before the first frame, e.g. "EC": edges and curvature
  int image_size = 800;  // of -output_image, square
  bool exit_immediately = false, verbose = false, help = false, version = false;
};

Arguments parse(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(arg + ": missing " + (arg == "-keys" ? "letters" : "file name"));
      return argv[++i];
    };
    if (arg == "-help" || arg == "--help" || arg == "-h") {
      a.help = true;
      return a;
    }
    if (cli::is_version_flag(arg)) {
      a.version = true;
      return a;
    }
    if (arg == "-output_image")
      a.output_image = value();
    else if (arg == "-output_mesh")
      a.output_mesh = value();
    else if (arg == "-exit_immediately")
      a.exit_immediately = true;
    else if (arg == "-keys")
      a.keys = value();
    else if (arg == "-image_size") {
      const std::string text = value();
      char* end = nullptr;
      const long size = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || size < 16 || size > 8192)
        throw UsageError("-image_size: expected a whole number of pixels from 16 to 8192, got '" + text + "'");
      a.image_size = static_cast<int>(size);
    } else if (arg == "-v")
      a.verbose = true;
    else if (arg.size() > 1 && arg[0] == '-')
      throw UsageError("unknown option '" + arg + "'");
    else if (a.input.empty())
      a.input = arg;
    else
      throw UsageError("unexpected argument '" + arg + "' (only IN is given without a leading '-')");
  }
  if (a.input.empty())
    throw UsageError(
        "expected IN (usage: meshview IN [-output_image IMG] [-output_mesh OUT] [-exit_immediately] [-keys LETTERS] "
        "[-image_size N] [-v])");
  for (const char c : a.keys)
    if (!std::isalpha(static_cast<unsigned char>(c)))
      throw UsageError(std::string("-keys: '") + c + "' is not a letter key");
  if (!a.output_image.empty()) image_format_for(a.output_image);
  return a;
}

// Both outputs are checked before any work, as meshpro checks its output.
void check_outputs(const Arguments& a) {
  if (!a.output_mesh.empty()) cli::check_output_path(a.input, a.output_mesh);
  if (!a.output_image.empty()) cli::check_output_location(a.input, a.output_image);
}

// The window's callbacks reach the controls through the window's user pointer; events ImGui
// wants (typing in a field, dragging the panel) stay with ImGui.
Controls& controls_of(GLFWwindow* w) { return *static_cast<Controls*>(glfwGetWindowUserPointer(w)); }

void install_callbacks(GLFWwindow* window) {
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int mods) {
    if (!ImGui::GetIO().WantCaptureKeyboard) controls_of(w).on_key(key, action, mods);
  });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
    Controls& c = controls_of(w);
    if (action == GLFW_RELEASE || !ImGui::GetIO().WantCaptureMouse) c.on_mouse_button(button, action, mods);
  });
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) { controls_of(w).on_cursor(x, y); });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
    if (!ImGui::GetIO().WantCaptureMouse) controls_of(w).on_scroll(dy);
  });
  glfwSetWindowSizeCallback(window, [](GLFWwindow* w, int width, int height) { controls_of(w).resize(width, height); });
}

// One frame of the scene and the overlays into an offscreen target of the image's size.
std::vector<uint8_t> render_image(int size, Renderer& renderer, const Session& session, Controls& controls) {
  const int saved_width = controls.width(), saved_height = controls.height();
  controls.resize(size, size);
  OffscreenTarget target(size, size);
  target.bind();
  renderer.draw(session, controls, size, size);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::GetIO().DisplaySize = ImVec2(static_cast<float>(size), static_cast<float>(size));
  ImGui::GetIO().DisplayFramebufferScale = ImVec2(1, 1);
  ImGui::NewFrame();
  draw_overlays(session, controls, renderer);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  std::vector<uint8_t> pixels = target.read();
  controls.resize(saved_width, saved_height);
  return pixels;
}

int run(int argc, char** argv) {
  const Arguments args = parse(argc, argv);
  if (args.help) {
    std::cout << kUsage;
    return 0;
  }
  if (args.version) {
    std::cout << cli::version_line("meshview") << "\n";
    return 0;
  }
  check_outputs(args);
  if (args.verbose) std::cerr << "meshview: " << cli::version_line("meshview") << "\n";
  const auto t0 = std::chrono::steady_clock::now();
  BuildReport repairs;
  Mesh mesh = read_mesh(args.input, &repairs);
  if (args.verbose) {
    std::cerr << "meshview: read " << args.input << ": " << std::fixed << std::setprecision(3)
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s -> "
              << mesh.num_vertices() << " vertices, " << mesh.num_faces() << " faces" << std::defaultfloat << "\n";
    if (repairs.any_repair()) std::cerr << "meshview: " << args.input << ": repaired: " << repairs.summary() << "\n";
  }
  Session session(std::move(mesh), args.verbose);
  Controls controls(session, std::cout, kWindowSize, kWindowSize);
  Window window(kWindowSize, kWindowSize, "meshview " + args.input, !args.exit_immediately, install_callbacks);
  glfwSetWindowUserPointer(window.handle(), &controls);
  // GLFW's key codes for letters are their upper-case ASCII codes.
  for (const char c : args.keys) controls.on_key(std::toupper(static_cast<unsigned char>(c)), GLFW_PRESS, 0);
  Renderer renderer;
  OperationsPanel panel(args.output_mesh.empty() ? "meshview_output.off" : args.output_mesh);

  if (!args.exit_immediately) {
    // Under -v, the drawing speed every few seconds: what "interactive" means on this machine.
    int frames = 0;
    double drawing_seconds = 0;
    auto report_start = std::chrono::steady_clock::now();
    while (!glfwWindowShouldClose(window.handle()) && !controls.quit_requested) {
      // Sleep between events, but keep drawing while an operation runs (its progress moves).
      if (session.running())
        glfwWaitEventsTimeout(0.1);
      else
        glfwWaitEventsTimeout(0.5);
      int fb_width, fb_height;
      window.framebuffer_size(fb_width, fb_height);
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      panel.draw(session, controls);
      draw_overlays(session, controls, renderer);
      ImGui::Render();
      const auto frame_start = std::chrono::steady_clock::now();
      renderer.draw(session, controls, fb_width, fb_height);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (args.verbose) {
        glFinish();  // so the time is the drawing's, not only its submission
        const auto now = std::chrono::steady_clock::now();
        drawing_seconds += std::chrono::duration<double>(now - frame_start).count();
        ++frames;
        if (now - report_start > std::chrono::seconds(3)) {
          std::cerr << "meshview: " << frames << " frames drawn in " << std::fixed << std::setprecision(1)
                    << 1000 * drawing_seconds / frames << " ms each on average (" << session.mesh().num_faces()
                    << " faces)" << std::defaultfloat << "\n";
          frames = 0;
          drawing_seconds = 0;
          report_start = now;
        }
      }
      if (controls.screenshot_requested) {
        controls.screenshot_requested = false;
        const std::string name = first_unused_image_name();
        try {
          write_image(name, fb_width, fb_height, read_pixels(fb_width, fb_height));
          std::cout << "wrote " << name << "\n" << std::flush;
        } catch (const Error& e) {
          std::cerr << "meshview: error: " << e.what() << "\n";
        }
      }
      glfwSwapBuffers(window.handle());
    }
    session.wait();
    session.poll();
  }
  if (!args.output_image.empty())
    write_image(args.output_image, args.image_size, args.image_size,
                render_image(args.image_size, renderer, session, controls));
  if (!args.output_mesh.empty()) session.save(args.output_mesh);
  return 0;
}

void on_signal(int sig) {
  remove_pending_temporary();
  std::_Exit(128 + sig);
}
}  // namespace

int main(int argc, char** argv) {
  apply_memory_policy(argv, file_argument_bytes(argc, argv) >= kHugePageInputBytes);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    return run(argc, argv);
  } catch (const Error& e) {
    std::cerr << "meshview: error: " << e.what() << "\n";
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    std::cerr << "meshview: error: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "meshview: error: " << e.what() << "\n";
    return 2;
  }
}
