#include "app/desktop/gl_window.h"

#include <cstdlib>
#include <string>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace ks::desktop {
namespace {

// GLFW reports errors through a callback; keep the last one for the message to the user.
std::string last_glfw_error = "no details";
void remember_glfw_error(int /*code*/, const char* description) {
  last_glfw_error = description != nullptr ? description : "no details";
}

GLFWwindow* create_window(const char* title, int width, int height) {
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  GLFWwindow* window = glfwCreateWindow(width, height, title, nullptr, nullptr);
  if (window == nullptr) {
    // Some displays (virtual ones in particular) offer no multisampled configuration.
    glfwWindowHint(GLFW_SAMPLES, 0);
    window = glfwCreateWindow(width, height, title, nullptr, nullptr);
  }
  return window;
}

}  // namespace

Result<GLFWwindow*> open_gl_window(const char* title, int width, int height) {
  glfwSetErrorCallback(remember_glfw_error);
  if (glfwInit() != GLFW_TRUE) {
    const char* display = std::getenv("DISPLAY");
    std::string message = "cannot open a window: " + last_glfw_error;
    message += display != nullptr ? " (DISPLAY is " : " (DISPLAY is not set";
    if (display != nullptr) message += display;
    message += "). Run it on a desktop, or under xvfb-run for --screenshot.";
    return Error{message};
  }
  GLFWwindow* window = create_window(title, width, height);
  if (window == nullptr) {
    glfwTerminate();
    return Error{"cannot create an OpenGL 3.3 core window: " + last_glfw_error};
  }
  glfwMakeContextCurrent(window);
  if (gladLoadGL(glfwGetProcAddress) == 0) {
    close_gl_window(window);
    return Error{"cannot load the OpenGL 3.3 core functions"};
  }
  glfwSwapInterval(1);
  glEnable(GL_MULTISAMPLE);
  return window;
}

void close_gl_window(GLFWwindow* window) {
  glfwDestroyWindow(window);
  glfwTerminate();
}

}  // namespace ks::desktop
