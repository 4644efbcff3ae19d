#include "viewer/vertex_lighting.h"

#include <vtkActor.h>
#include <vtkProperty.h>
#include <vtkShaderProperty.h>

#include <string>

namespace hanim::viewer {

namespace {

// The uniforms VTK's fragment shader declares for lit surfaces and sets every draw; declared in
// the vertex shader too they are the same program uniforms, so VTK's values reach it.
std::string vertexDeclarations(int lights) {
  std::string s =
      "//VTK::Light::Dec\n"
      "uniform float ambientIntensity;\n"
      "uniform float diffuseIntensity;\n"
      "uniform vec3 ambientColorUniform;\n"
      "uniform vec3 diffuseColorUniform;\n"
      "uniform float specularIntensity;\n"
      "uniform vec3 specularColorUniform;\n"
      "uniform float specularPowerUniform;\n"
      "out vec3 hanimLitColor;\n";
  for (int i = 0; i < lights; ++i) {
    const std::string n = std::to_string(i);
    s += "uniform vec3 lightColor" + n + ";\nuniform vec3 lightDirectionVC" + n + ";\n";
  }
  return s;
}

// VTK 9.1's fragment light loop for directional lights (vtkOpenGLPolyDataMapper, light
// complexity 2), on the vertex's view-space normal and position.
std::string vertexLighting(int lights) {
  std::string s =
      "//VTK::Light::Impl\n"
      "  {\n"
      "  vec3 n = normalize(normalVCVSOutput);\n"
      "  vec3 toEye = normalize(-vertexVCVSOutput.xyz);\n"
      "  vec3 diffuse = vec3(0.0);\n"
      "  vec3 specular = vec3(0.0);\n"
      "  float df;\n"
      "  float sf;\n";
  for (int i = 0; i < lights; ++i) {
    const std::string n = std::to_string(i);
    s += "  df = max(0.0, dot(n, -lightDirectionVC" + n +
         "));\n"
         "  diffuse += df * lightColor" +
         n +
         ";\n"
         "  sf = sign(df) * pow(max(0.0, dot(reflect(lightDirectionVC" +
         n +
         ", n), toEye)), specularPowerUniform);\n"
         "  specular += sf * lightColor" +
         n + ";\n";
  }
  s += "  hanimLitColor = ambientIntensity * ambientColorUniform + diffuse * (diffuseIntensity * diffuseColorUniform)\n"
       "    + specular * (specularIntensity * specularColorUniform);\n"
       "  }\n";
  return s;
}

}  // namespace

bool useVertexLighting(vtkActor* actor, int lights) {
  vtkProperty* p = actor->GetProperty();
  if (lights < 2 || lights > 6 || !p->GetBackfaceCulling() || p->GetFrontfaceCulling() || !p->GetLighting())
    return false;
  vtkShaderProperty* sp = actor->GetShaderProperty();
  sp->AddVertexShaderReplacement("//VTK::Light::Dec", true, vertexDeclarations(lights), false);
  sp->AddVertexShaderReplacement("//VTK::Light::Impl", true, vertexLighting(lights), false);
  // The fragment shader takes the interpolated colour; replacing VTK's tag before VTK sees it
  // leaves VTK's own light loop out (its now unused code and uniforms are compiled away).
  sp->AddFragmentShaderReplacement("//VTK::Light::Dec", true, "//VTK::Light::Dec\nin vec3 hanimLitColor;\n", false);
  sp->AddFragmentShaderReplacement("//VTK::Light::Impl", true, "  fragOutput0 = vec4(hanimLitColor, opacity);\n",
                                   false);
  return true;
}

}  // namespace hanim::viewer
