#include "viewer/controls.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <ostream>

#include "approx/mesh/bounding_box.h"

namespace meshpro::viewer {

Controls::Controls(Session& session, std::ostream& out, int width, int height)
    : session_(session), out_(out), width_(width), height_(height) {
  cursor_x_ = width / 2.0;
  cursor_y_ = height / 2.0;
  reframe();
}

void Controls::reframe() { camera.frame(bounding_box(session_.mesh())); }

void Controls::resize(int width, int height) {
  width_ = width;
  height_ = height;
}

double next_crease_angle(double degrees) {
  for (const double step : kCreaseAngleSteps)
    if (step > degrees) return step;
  return kCreaseAngleSteps[0];
}

void Controls::on_key(int key, int action, int /*mods*/) {
  if (action != GLFW_PRESS) return;
  switch (key) {  // GLFW reports letters by key, so either case arrives as the same code
    case GLFW_KEY_F:
      display.faces = !display.faces;
      break;
    case GLFW_KEY_S:
      display.smooth = !display.smooth;
      break;
    case GLFW_KEY_A:
      display.crease_degrees = next_crease_angle(display.crease_degrees);
      break;
    case GLFW_KEY_E:
      display.edges = !display.edges;
      break;
    case GLFW_KEY_V:
      display.vertices = !display.vertices;
      break;
    case GLFW_KEY_I:
      display.vertex_ids = !display.vertex_ids;
      break;
    case GLFW_KEY_N:
      display.normals = !display.normals;
      break;
    case GLFW_KEY_C:
      display.curvature = !display.curvature;
      break;
    case GLFW_KEY_B:
      display.bounding_box = !display.bounding_box;
      break;
    case GLFW_KEY_P:
      display.show_pick = !display.show_pick;
      break;
    case GLFW_KEY_SPACE:
      pick_at_cursor();
      break;
    case GLFW_KEY_F1:
      screenshot_requested = true;
      break;
    case GLFW_KEY_Q:
    case GLFW_KEY_ESCAPE:
      quit_requested = true;
      break;
    default:
      break;
  }
}

void Controls::on_mouse_button(int button, int action, int mods) {
  if (action == GLFW_RELEASE) {
    drag_ = Drag::None;
    return;
  }
  if (button == GLFW_MOUSE_BUTTON_RIGHT) {
    operations_menu_requested = true;
  } else if (button == GLFW_MOUSE_BUTTON_MIDDLE) {
    drag_ = Drag::Zoom;
  } else if (button == GLFW_MOUSE_BUTTON_LEFT) {
    drag_ = (mods & GLFW_MOD_SHIFT) ? Drag::Zoom : (mods & GLFW_MOD_CONTROL) ? Drag::Pan : Drag::Rotate;
  }
}

void Controls::on_cursor(double x, double y) {
  const double dx = x - cursor_x_, dy = y - cursor_y_;
  cursor_x_ = x;
  cursor_y_ = y;
  switch (drag_) {
    case Drag::Rotate:
      camera.rotate(dx, dy, width_, height_);
      break;
    case Drag::Zoom:
      camera.zoom(dy, height_);
      break;
    case Drag::Pan:
      camera.pan(dx, dy, height_);
      break;
    case Drag::None:
      break;
  }
}

void Controls::on_scroll(double dy) { camera.zoom(-0.1 * dy * height_, height_); }

void Controls::pick_at_cursor() {
  pick = pick_face(session_.mesh(), camera.ray_through(cursor_x_, cursor_y_, width_, height_));
  if (!pick) {
    out_ << "no face under the cursor\n";
    return;
  }
  out_ << "face " << pick->face << ": area " << pick->area << ", hit point (" << pick->point.x << ", " << pick->point.y
       << ", " << pick->point.z << ")\n";
  out_.flush();
}

}  // namespace meshpro::viewer
