// The shadow pass (app/render/shadow_pass.h): the model's depth seen from a light, one layer of
// the shadow maps at a time. Depth alone: no normal, no material, no fragment output.

layout(location = 0) in vec3 aPosition;

uniform mat4 uLightFromModel; // the layer's light projection and view, times the model's transform

void main() {
    gl_Position = uLightFromModel * vec4(aPosition, 1.0);
}
