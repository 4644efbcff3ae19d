// The main of a pha-studio Qt Test suite: an X display first (DISPLAY as given, else a private
// Xvfb: viewer/headless_display.h), the OpenGL format of the VTK view with MSAA off, then the
// QApplication and the suite's test object.
#pragma once

#include "viewer/headless_display.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QSurfaceFormat>
#include <QTest>

#include <cstdio>
#include <cstdlib>

#define HANIM_STUDIO_TEST_MAIN(TestClass)                                       \
  int main(int argc, char** argv) {                                             \
    if (const std::string why = hanim::viewer::ensureDisplay(); !why.empty()) { \
      std::fprintf(stderr, "no X display: %s\n", why.c_str());                  \
      return 1;                                                                 \
    }                                                                           \
    QSurfaceFormat format = QVTKOpenGLNativeWidget::defaultFormat();            \
    format.setSamples(0);                                                       \
    QSurfaceFormat::setDefaultFormat(format);                                   \
    QApplication app(argc, argv);                                               \
    TestClass suite;                                                            \
    return QTest::qExec(&suite, argc, argv);                                    \
  }
