# The viewer layer: GLFW window, headless EGL context, MuJoCo rendering, overlays, video.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL GLX)
find_package(PNG REQUIRED)
poise_layer(viewer
  SOURCES offscreen.cc png_writer.cc video_writer.cc overlays.cc figures.cc hud.cc camera.cc
          scene_renderer.cc recorder.cc script.cc window.cc viewer.cc
  DEPS poise::sim poise::io PkgConfig::GLFW3 OpenGL::OpenGL OpenGL::EGL OpenGL::GLX PNG::PNG fmt::fmt)
