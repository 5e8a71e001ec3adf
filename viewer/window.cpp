#include "viewer/window.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <string>

#include "approx/common/errors.h"

namespace meshpro::viewer {

namespace {
std::string last_glfw_error;
void remember_glfw_error(int /*code*/, const char* description) { last_glfw_error = description ? description : ""; }
}  // namespace

Window::Window(int width, int height, const std::string& title, bool visible,
               const std::function<void(GLFWwindow*)>& install_callbacks) {
  glfwSetErrorCallback(remember_glfw_error);
  if (!glfwInit())
    throw Error(ErrorKind::Input, "cannot open a window: " + last_glfw_error +
                                      " (no display? set DISPLAY, or run under xvfb-run for images without a screen)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string why = last_glfw_error;
    glfwTerminate();
    throw Error(ErrorKind::Input, "cannot create an OpenGL 3.3 core window: " + why);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  if (install_callbacks) install_callbacks(window_);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the user's folder
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);  // chains to callbacks installed before it
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

Window::~Window() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void Window::framebuffer_size(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }
void Window::window_size(int& width, int& height) const { glfwGetWindowSize(window_, &width, &height); }

}  // namespace meshpro::viewer
