# pha-view: VTK rendering, interaction, HUD, off-screen capture (viewers.md).
if(NOT HANIM_BUILD_VIEWER)
  return()
endif()
# Qt 5 first, when it is installed: Debian's VTK exports its Qt module (GUISupportQt, for
# pha-studio) with Qt5::OpenGL in its link interface, and that target must exist when VTK's
# targets are read. The viewer itself does not link Qt.
find_package(Qt5 5.15 QUIET COMPONENTS Widgets OpenGL Test)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonColor CommonDataModel FiltersCore FiltersSources IOImage
  RenderingCore RenderingOpenGL2 RenderingFreeType InteractionStyle
  ChartsCore RenderingContext2D RenderingContextOpenGL2 ViewsContext2D)
file(GLOB HANIM_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER HANIM_VIEWER_SOURCES EXCLUDE REGEX "(_main|leak_check)\\.cpp$")
if(HANIM_VIEWER_SOURCES)
  add_library(hanim_viewer STATIC ${HANIM_VIEWER_SOURCES})
  # glFlush (gpu_skinning.cpp): the GLVND library VTK uses; GLX and Xlib: the display check and
  # the X error handlers (x_display.cpp)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
  find_package(X11 REQUIRED)
  target_link_libraries(hanim_viewer PUBLIC hanim_core ${VTK_LIBRARIES} OpenGL::OpenGL OpenGL::GLX X11::X11)
  if(TARGET hanim_pha)
    target_link_libraries(hanim_viewer PUBLIC hanim_pha)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/pha_view_main.cpp)
    add_executable(pha-view pha_view_main.cpp)
    if(HANIM_SANITIZE)
      target_sources(pha-view PRIVATE leak_check.cpp)  # see leak_check.cpp
    endif()
    target_link_libraries(pha-view PRIVATE hanim_viewer)
    # `.x3d` clip files are converted by running the x3d2ogre program (x3d_clip_tool.h). No
    # add_dependencies on it: `cmake --graphviz` draws build-order edges like links, and the
    # viewer's graph is to show that it reaches neither the converters nor libxslt.
    vtk_module_autoinit(TARGETS pha-view MODULES ${VTK_LIBRARIES})
  endif()
  vtk_module_autoinit(TARGETS hanim_viewer MODULES ${VTK_LIBRARIES})
endif()

# pha-studio, the program editor (Qt 5 Widgets with the viewer in a QVTKOpenGLNativeWidget).
add_subdirectory(studio)
