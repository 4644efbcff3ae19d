// X3D and BVH clip files converted once: the editor links its program after every edit, and a
// clip file's conversion (a converter run) is the slow part of a link. The cache remembers each
// file's result by path, size and modification time, so a file changed on disk is converted again.
#pragma once

#include "pha/clip_source.h"

namespace hanim::pha::edit {

/// A clip loader that calls `convert` for a file it has not converted in this state (path, size
/// and modification time to the nanosecond), and otherwise returns the copy it kept. Failures are
/// not kept: the next call tries again. The loader shares its cache with its copies; it is not
/// thread-safe.
X3dClipLoader cachingClipLoader(X3dClipLoader convert);

}  // namespace hanim::pha::edit
