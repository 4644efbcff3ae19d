// pha-studio: the visual PHA program editor (docs/pha-studio.md).
#include "viewer/studio/studio_app.h"

int main(int argc, char** argv) { return hanim::studio::runStudio(argc, argv); }
