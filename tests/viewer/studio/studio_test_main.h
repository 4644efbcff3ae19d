// The main of a pha-studio Qt Test suite: HANIM_STUDIO_TEST_MAIN(TestClass) makes an X display
// (viewer/headless_display.h: DISPLAY as given, else a private Xvfb; Qt's offscreen platform
// cannot make the VTK view's OpenGL context), sets the surface format QVTKOpenGLNativeWidget needs
// before the QApplication exists, points the viewer at this build's x3d2ogre (the suites run from
// build/tests/viewer/studio, where the viewer's own search does not find it), and runs the suite.
#pragma once

#include "viewer/headless_display.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QSurfaceFormat>
#include <QTest>

#include <cstdio>
#include <cstdlib>
#include <string>

#define HANIM_STUDIO_TEST_MAIN(TestClass)                                      \
  int main(int argc, char** argv) {                                            \
    const std::string noDisplay = hanim::viewer::ensureDisplay();              \
    if (!noDisplay.empty()) {                                                  \
      std::fprintf(stderr, "%s\n", noDisplay.c_str());                         \
      return 1;                                                                \
    }                                                                          \
    ::setenv("HANIM_X3D2OGRE", HANIM_BINARY_DIR "/converters/x3d2ogre", 0);    \
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat()); \
    QApplication app(argc, argv);                                              \
    TestClass suite;                                                           \
    return QTest::qExec(&suite, argc, argv);                                   \
  }
