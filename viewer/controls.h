#pragma once
// Keys, mouse and camera of meshview (../shared/spec/cli.md). GLFW's callbacks forward their
// arguments here unchanged, so the tests drive the same functions a user does.
#include <iosfwd>
#include <optional>

#include "viewer/camera.h"
#include "viewer/picking.h"
#include "viewer/session.h"
#include "viewer/shading_normals.h"

namespace meshpro::viewer {

struct DisplayOptions {
  bool faces = true;
  bool smooth = true;  // smooth (vertex normals) or flat (face normals) shading
  // Smooth shading keeps edges sharper than this flat-sided (180: smooth across every edge).
  double crease_degrees = kDefaultCreaseDegrees;
  bool edges = false;
  bool vertices = false;
  bool vertex_ids = false;
  bool normals = false;
  bool curvature = false;
  bool bounding_box = false;
  bool show_pick = true;
};

// The crease angles the A key steps through; the last, 180, turns sharp edges off.
inline constexpr double kCreaseAngleSteps[] = {30, 45, 60, 90, 180};
double next_crease_angle(double degrees);

class Controls {
 public:
  // Picks print to `out`. The camera is framed on the session's mesh.
  Controls(Session& session, std::ostream& out, int width = 800, int height = 800);

  // The arguments of GLFW's key, mouse-button, cursor-position and scroll callbacks.
  void on_key(int key, int action, int mods);
  void on_mouse_button(int button, int action, int mods);
  void on_cursor(double x, double y);
  void on_scroll(double dy);
  void resize(int width, int height);
  // True while a drag the controls own is under way; the panel does not get those events.
  bool dragging() const { return drag_ != Drag::None; }

  void pick_at_cursor();  // space
  void reframe();         // the camera back to its start around the current mesh

  DisplayOptions display;
  Camera camera;
  std::optional<Pick> pick;
  bool quit_requested = false;
  bool screenshot_requested = false;       // F1; the window loop writes imageN.png
  bool operations_menu_requested = false;  // the right button: the window loop opens the menu
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  enum class Drag { None, Rotate, Zoom, Pan };
  Session& session_;
  std::ostream& out_;
  int width_, height_;
  double cursor_x_ = 0, cursor_y_ = 0;
  Drag drag_ = Drag::None;
};

}  // namespace meshpro::viewer
