// Where the viewer skins: on the CPU into the drawn arrays every frame, or in the vertex shader.
#pragma once

#include <string>

namespace hanim::viewer {

enum class SkinningMode {
  Cpu,  ///< cpu_skinning.h: skin into the vtkPoints/normals every frame (VTK re-uploads them)
  Gpu,  ///< gpu_skinning.h: bind pose uploaded once, one matrix per bone as a shader uniform
};

inline const char* skinningName(SkinningMode m) { return m == SkinningMode::Gpu ? "gpu" : "cpu"; }

}  // namespace hanim::viewer
