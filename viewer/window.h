#pragma once
// A GLFW window with an OpenGL 3.3 core context and Dear ImGui on it; GLFW and ImGui are set up
// and torn down here only.
#include <functional>
#include <string>

struct GLFWwindow;

namespace meshpro::viewer {

class Window {
 public:
  // Throws meshpro::Error (exit 2) when there is no display or no OpenGL 3.3, naming what to do.
  // `install_callbacks` sets the window's own GLFW callbacks; ImGui's are put in front of them.
  Window(int width, int height, const std::string& title, bool visible,
         const std::function<void(GLFWwindow*)>& install_callbacks);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;
  GLFWwindow* handle() const { return window_; }
  void framebuffer_size(int& width, int& height) const;
  void window_size(int& width, int& height) const;

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace meshpro::viewer
