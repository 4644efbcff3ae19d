// Per-vertex (Gouraud) lighting for the figures: VTK 9.1 lights every fragment; on llvmpipe that
// light loop is most of a frame (bench/README.md). A figure's skin has a few pixels per triangle,
// so lighting its vertices and interpolating the colour looks the same and costs far less.
#pragma once

class vtkActor;

namespace hanim::viewer {

/// How a figure's surfaces are lit (`--shading`).
enum class Shading { Vertex, Fragment };

/// Moves the actor's lighting into the vertex shader: the same formula VTK's fragment shader uses
/// for `lights` directional lights (ambient + Σ diffuse + Σ specular, VTK's uniforms and light
/// order), evaluated per vertex and interpolated. Textures still modulate per fragment. Only for
/// actors whose back faces are culled (VTK flips the normal of back faces per fragment, which a
/// vertex cannot know): returns false, and changes nothing, otherwise or when `lights` is not 2..6
/// (VTK's light-kit shader path; 1 light takes VTK's headlight path).
bool useVertexLighting(vtkActor* actor, int lights);

}  // namespace hanim::viewer
